// flowcave: flow visualization for CAVEs, tiled walls and desktops. One executable; each
// subcommand is one job (see --help).
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "bench/bench_commands.h"
#include "master/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"flowcave: traces, extrudes and renders 3D flow for CAVEs, tiled walls and desktops"};
  app.require_subcommand(1);
  const fc::CommandRun commands[] = {fc::add_trace_command(app), fc::add_extrude_command(app), fc::add_render_command(app), fc::add_check_frustum_command(app), fc::add_run_command(app), fc::add_scene_command(app), fc::add_compare_command(app), fc::add_implicit_command(app),
                                      fc::add_bench_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const fc::CommandRun& run : commands) {
      const int rc = run();
      if (rc >= 0) return rc;
    }
  } catch (const CLI::Error& e) {
    std::fprintf(stderr, "flowcave: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flowcave: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
