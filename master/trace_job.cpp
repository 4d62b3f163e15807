#include "master/trace_job.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/attributes/feature_selection.h"
#include "gpu/seed/seeding.h"
#include "master/fields/analytic_fields.h"
#include "master/io/field_file.h"
#include "master/io/field_samples.h"
#include "master/io/read_limits.h"
#include "master/io/seed_file.h"

namespace fc {

FieldSource field_source(const DataSpec& d) {
  FieldSource f;
  f.name_or_path = d.field;
  f.dims = d.dims;
  f.time = d.time;
  f.read.array = d.array;
  f.read.nan_as_zero = d.nan_as_zero;
  return f;
}

SeedSpec seed_spec(const SeedingSpec& g) {
  auto at = [](const auto& a, std::size_t i) { return glm::vec3(a[i], a[i + 1], a[i + 2]); };
  SeedSpec s;
  s.placement = g.placement;
  s.count = std::size_t(g.count);
  s.random_seed = g.random_seed;
  if (g.box) s.box = Box{at(*g.box, 0), at(*g.box, 3)};
  if (g.rake) s.rake_from = at(*g.rake, 0), s.rake_to = at(*g.rake, 3);
  if (g.plane) s.plane_origin = at(*g.plane, 0), s.plane_u = at(*g.plane, 3), s.plane_v = at(*g.plane, 6);
  s.plane_resolution = g.plane_resolution;
  s.file = g.file;
  return s;
}

VectorField load_field(const FieldSource& s) {
  for (const std::string& n : analytic_field_names()) {
    if (s.name_or_path != n) continue;
    // Dims come from a command line or an edit of a running session: held to the readers' cap.
    const std::uint64_t samples = std::uint64_t(s.dims.x) * std::uint64_t(s.dims.y) * std::uint64_t(s.dims.z);
    check_allocation(n, samples * sizeof(glm::vec3), "the " + n + " field of " + std::to_string(s.dims.x) + "x" + std::to_string(s.dims.y) + "x" +
                                                         std::to_string(s.dims.z) + " samples");
    return make_named_field(n, s.dims, s.time);
  }
  if (!std::filesystem::exists(s.name_or_path)) {
    std::string known;
    for (const auto& n : analytic_field_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--field '" + s.name_or_path + "': no such file, and not a built-in field (" + known + ")");
  }
  std::vector<std::string> notes;
  VectorField f = read_field_file(s.name_or_path, s.read, &notes);
  for (const std::string& n : notes) std::fprintf(stderr, "flowcave: %s: %s\n", s.name_or_path.c_str(), n.c_str());
  if (const std::size_t nan = nan_sample_count(f)) {
    std::fprintf(stderr, "flowcave: %s: %zu of %zu samples (%.2f %%) are NaN: masked, lines stop there (--nan-as-zero reads them as zero)\n",
                 s.name_or_path.c_str(), nan, f.samples.size(), 100.0 * double(nan) / double(f.samples.size()));
  }
  return f;
}

std::vector<float> load_mean_scalar(const FieldSource& s, const std::string& name) {
  if (name.empty() || is_field_quantity(name)) return {};
  for (const std::string& n : analytic_field_names())
    if (s.name_or_path == n)
      throw std::invalid_argument("mean: \"" + name + "\" is not velocity_magnitude, vorticity_magnitude or normalized_helicity, and the built-in " + n +
                                  " field has no point arrays (a field file's one-component array can be averaged)");
  return read_field_scalar(s.name_or_path, name);
}

std::vector<glm::vec3> place_seeds(const SeedSpec& s, const VectorField& field) {
  switch (s.placement) {
    case SeedPlacement::Random: return seed_stratified(s.box.value_or(bounds(field)), s.count, s.random_seed);
    case SeedPlacement::LineRake: return seed_line_rake(s.rake_from, s.rake_to, s.count);
    case SeedPlacement::PlaneRake:
      return seed_plane_rake(s.plane_origin, s.plane_u, s.plane_v, s.plane_resolution.x, s.plane_resolution.y);
    case SeedPlacement::File: return read_seed_file(s.file);
  }
  throw std::logic_error("unknown seed placement");
}

TracedLines trace_with_attributes(const VectorField& field, const std::vector<glm::vec3>& seeds,
                                  const TraceParams& params, const std::vector<LineFilter>& filters,
                                  const Backend& backend, const TraceProgress& progress) {
  using clock = std::chrono::steady_clock;
  auto secs = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  TracedLines out;
  const auto t0 = clock::now();
  TraceResult r = trace_lines(field, seeds, params, backend, progress.trace);
  const auto t1 = clock::now();
  out.seeds = seeds.size();
  out.seeds_outside = r.seeds_outside;
  out.seeds_stationary = r.seeds_stationary;
  compute_curve_attributes(r.lines, backend);
  compute_feature_selections(r.lines, backend);
  compute_field_attributes(r.lines, field, backend, progress.attributes);
  std::vector<float> seed_index(r.seed_of_line.begin(), r.seed_of_line.end());
  r.lines.set_line_attribute("seed", std::move(seed_index));
  const auto t2 = clock::now();
  out.trace_seconds = secs(t0, t1);
  out.attribute_seconds = secs(t1, t2);
  if (filters.empty()) {
    out.lines = std::move(r.lines);
  } else {
    FilterResult f = filter_lines(r.lines, filters, backend);
    out.filtered_out = r.lines.line_count() - f.lines.line_count();
    out.lines = std::move(f.lines);
    out.filter_seconds = secs(t2, clock::now());
  }
  return out;
}

}  // namespace fc
