#pragma once
// What `flowcave trace` and `flowcave bench trace` do, as plain data and two functions: where
// the field comes from, where the seeds go, and the pipeline trace -> attributes -> filter.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/vector_int2.hpp>
#include <glm/ext/vector_int3.hpp>
#include <glm/vec3.hpp>

#include "config/scene_spec.h"
#include "core/line_set.h"
#include "core/vector_field.h"
#include "gpu/backend/backend.h"
#include "gpu/filter/filter_lines.h"
#include "gpu/trace/trace.h"
#include "master/io/vtk_legacy.h"

namespace fc {

struct FieldSource {
  std::string name_or_path = "tornado";  // a built-in field name or a file
  glm::ivec3 dims{64};                   // built-in fields only
  float time = 0.f;                      // tornado only
  FieldReadOptions read;
};

struct SeedSpec {
  SeedPlacement placement = SeedPlacement::Random;
  std::size_t count = 1000;          // Random, LineRake
  std::uint64_t random_seed = 1;     // Random
  std::optional<Box> box;            // Random: sub-box (default: the whole domain)
  glm::vec3 rake_from{0.f}, rake_to{0.f};                // LineRake
  glm::vec3 plane_origin{0.f}, plane_u{0.f}, plane_v{0.f};  // PlaneRake
  glm::ivec2 plane_resolution{10, 10};
  std::filesystem::path file;        // File
};

// The field and the seeds a scene spec names.
FieldSource field_source(const DataSpec& data);
SeedSpec seed_spec(const SeedingSpec& seeding);

VectorField load_field(const FieldSource& source);
// The field file's point array `name` for the implicit flow's mean along paths (std::invalid_argument
// naming "mean" for a built-in field, InputError naming the file for a missing array); empty for
// the field's own quantities (is_field_quantity), which the stage computes.
std::vector<float> load_mean_scalar(const FieldSource& source, const std::string& name);
std::vector<glm::vec3> place_seeds(const SeedSpec& spec, const VectorField& field);

struct TracedLines {
  LineSet lines;
  std::size_t seeds = 0, seeds_outside = 0, seeds_stationary = 0, filtered_out = 0;
  double trace_seconds = 0, attribute_seconds = 0, filter_seconds = 0;
};

// Progress of the two long stages (seeds traced, vertices given attributes).
struct TraceProgress {
  ProgressFn trace, attributes;
};

// Trace, curve and field attributes, then the filters (if any).
TracedLines trace_with_attributes(const VectorField& field, const std::vector<glm::vec3>& seeds,
                                  const TraceParams& params, const std::vector<LineFilter>& filters,
                                  const Backend& backend, const TraceProgress& progress = {});

}  // namespace fc
