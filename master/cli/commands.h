#pragma once
// The subcommands of the flowcave executable. Each registers its options on the app and
// returns the function that runs it (exit code).
#include <functional>

#include <CLI/CLI.hpp>

namespace fc {

using CommandRun = std::function<int()>;

CommandRun add_trace_command(CLI::App& app);
CommandRun add_extrude_command(CLI::App& app);
CommandRun add_render_command(CLI::App& app);
CommandRun add_check_frustum_command(CLI::App& app);
CommandRun add_run_command(CLI::App& app);
CommandRun add_scene_command(CLI::App& app);
CommandRun add_compare_command(CLI::App& app);
CommandRun add_implicit_command(CLI::App& app);
// `flowcave bench ...`: bench/bench_commands.h.

}  // namespace fc
