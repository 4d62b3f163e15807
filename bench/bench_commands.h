#pragma once
// The benchmarks, `flowcave bench NAME`: each prints JSON lines (medians of several runs).
#include "master/cli/commands.h"

namespace fc {

// `flowcave bench` with every benchmark below registered on it.
CommandRun add_bench_command(CLI::App& app);
// The benchmarks of their own files, registered on the bench command by add_bench_command.
CommandRun add_bench_channels_command(CLI::App& bench);
CommandRun add_bench_broadcast_command(CLI::App& bench);
CommandRun add_bench_ao_command(CLI::App& bench);
CommandRun add_bench_input_command(CLI::App& bench);
CommandRun add_bench_edits_command(CLI::App& bench);
CommandRun add_bench_implicit_command(CLI::App& bench);

}  // namespace fc
