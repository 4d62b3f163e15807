#pragma once
// Command-line options shared by `flowcave trace` and `flowcave bench trace`, parsed into the
// plain structs of trace_job.h.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "gpu/filter/filter_lines.h"
#include "core/trace_params.h"
#include "config/enum_names.h"
#include "master/cli/backend_options.h"
#include "master/trace_job.h"

namespace fc {

struct TraceOptions {
  FieldSource field;
  SeedSpec seeds;
  TraceParams trace;
  std::vector<LineFilter> filters;
  BackendOptions backend;

  // Raw strings, checked in finish().
  std::string dims = "64";
  std::string seeding = "random";
  std::string integrator = "rk4";
  std::string direction = "forward";
  std::string step_unit = "cell";
  std::vector<float> box, rake, plane;
  std::string plane_resolution = "10x10";
  std::vector<std::string> filter_texts;
  std::string frame = "none";
};

void add_trace_options(CLI::App& app, TraceOptions& o);
// "N" or "NXxNYxNZ", each 2..2048; throws CLI::ValidationError naming `option`.
glm::ivec3 parse_dims(const std::string& text, const std::string& option = "--dims");
// Validates and converts the raw strings; throws CLI::ValidationError naming the option.
// `whole`: the command line alone says everything (no scene file fills in), so a placement
// without its rake, plane or file is refused here too.
void finish_trace_options(TraceOptions& o, bool whole = true);

}  // namespace fc
