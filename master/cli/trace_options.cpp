#include "master/cli/trace_options.h"

#include <charconv>
#include <cmath>

#include "config/enum_names.h"

namespace fc {

glm::ivec3 parse_dims(const std::string& s, const std::string& option) {
  std::vector<int> v;
  std::string_view rest = s;
  while (!rest.empty()) {
    int x = 0;
    const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), x);
    if (ec != std::errc()) break;
    v.push_back(x);
    rest.remove_prefix(std::size_t(end - rest.data()));
    if (!rest.empty() && (rest.front() == 'x' || rest.front() == ',')) rest.remove_prefix(1);
    else break;
  }
  if (!rest.empty() || (v.size() != 1 && v.size() != 3)) {
    throw CLI::ValidationError(option, "'" + s + "' is not N or NXxNYxNZ (e.g. 128 or 64x64x32)");
  }
  const glm::ivec3 d = v.size() == 1 ? glm::ivec3(v[0]) : glm::ivec3(v[0], v[1], v[2]);
  if (d.x < 2 || d.y < 2 || d.z < 2 || d.x > 2048 || d.y > 2048 || d.z > 2048) {
    throw CLI::ValidationError(option, "'" + s + "': each dimension must be between 2 and 2048");
  }
  return d;
}

namespace {

template <class E, std::size_t N>
E pick(const std::string& option, const std::string& value, const NameTable<E, N>& table) {
  if (const std::optional<E> e = value_of(table, value)) return *e;
  std::string known;
  for (const auto& [e, name] : table) known += (known.empty() ? "" : ", ") + std::string(name);
  throw CLI::ValidationError(option, "'" + value + "' is not one of: " + known);
}

glm::vec3 vec3_at(const std::vector<float>& v, std::size_t i) { return glm::vec3(v[i], v[i + 1], v[i + 2]); }

}  // namespace

void add_trace_options(CLI::App& app, TraceOptions& o) {
  app.add_option("--field", o.field.name_or_path, "built-in field (tornado, abc, uniform, rotation, helix) or a file (.vtk, .vti, .json raw header)")
      ->capture_default_str();
  app.add_option("--dims", o.dims, "grid size of a built-in field: N or NXxNYxNZ")->capture_default_str();
  app.add_option("--time", o.field.time, "tornado time parameter")->capture_default_str();
  app.add_option("--array", o.field.read.array, "point array to read from a field file (default: the vectors)");
  app.add_flag("--nan-as-zero", o.field.read.nan_as_zero, "read NaN vectors in a field file as zero (default: masked, lines stop there)");
  app.add_option("--seeding", o.seeding, "random (stratified), line, plane or file")->capture_default_str();
  app.add_option("--seeds", o.seeds.count, "number of seeds (random, line)")->capture_default_str();
  app.add_option("--random-seed", o.seeds.random_seed, "seed number for random seeding")->capture_default_str();
  app.add_option("--seed-box", o.box, "random seeding in x0,y0,z0,x1,y1,z1 (default: the domain)")->delimiter(',')->expected(6);
  app.add_option("--rake", o.rake, "line rake from x0,y0,z0 to x1,y1,z1")->delimiter(',')->expected(6);
  app.add_option("--plane", o.plane, "plane rake: origin,u,v (9 numbers)")->delimiter(',')->expected(9);
  app.add_option("--plane-res", o.plane_resolution, "plane rake resolution NUxNV")->capture_default_str();
  app.add_option("--seed-file", o.seeds.file, "seed file: one 'x y z' per line");
  app.add_option("--integrator", o.integrator, "rk4 (fixed step) or rk45 (adaptive Dormand-Prince)")->capture_default_str();
  app.add_option("--direction", o.direction, "forward, backward or both")->capture_default_str();
  app.add_option("--step", o.trace.step, "step length (RK45: initial step)")->capture_default_str();
  app.add_option("--step-unit", o.step_unit, "cell (fraction of the smallest grid spacing) or world")->capture_default_str();
  app.add_option("--tolerance", o.trace.tolerance, "RK45 error per step, in step units")->capture_default_str();
  app.add_option("--min-step", o.trace.min_step, "RK45 smallest step")->capture_default_str();
  app.add_option("--max-step", o.trace.max_step, "RK45 largest step")->capture_default_str();
  app.add_option("--max-steps", o.trace.max_steps, "steps per direction")->capture_default_str();
  app.add_option("--max-length", o.trace.max_length, "arc length per direction, world units");
  app.add_option("--min-speed", o.trace.min_speed, "speed below which a line stops (critical point)")->capture_default_str();
  app.add_option("--frame", o.frame,
                 "ribbon normals (two-particle frame tracking): none, linearized (companion at an infinitesimal "
                 "offset, no extra samples) or companion (a second particle at --frame-offset)")
      ->capture_default_str();
  app.add_option("--frame-offset", o.trace.frame_offset, "companion particle distance, in step units")->capture_default_str();
  app.add_option("--filter", o.filter_texts, "keep lines whose per-line attribute passes, e.g. length>=0.2 (repeatable)");
  add_backend_options(app, o.backend);
}

void finish_trace_options(TraceOptions& o, bool whole) {
  o.field.dims = parse_dims(o.dims);
  o.seeds.placement = pick("--seeding", o.seeding, kSeedPlacementNames);
  o.trace.integrator = pick("--integrator", o.integrator, kIntegratorNames);
  o.trace.direction = pick("--direction", o.direction, kDirectionNames);
  o.trace.step_unit = pick("--step-unit", o.step_unit, kStepUnitNames);
  o.trace.frame = pick("--frame", o.frame, kFrameModeNames);
  if (!o.box.empty()) {
    const Box b{vec3_at(o.box, 0), vec3_at(o.box, 3)};
    for (float v : o.box)
      if (!std::isfinite(v)) throw CLI::ValidationError("--seed-box", "every number must be finite");
    // A flat box is fine (seeds on a plane region); an inverted one is a mistake.
    if (!(b.lower.x <= b.upper.x && b.lower.y <= b.upper.y && b.lower.z <= b.upper.z)) {
      throw CLI::ValidationError("--seed-box", "lower corner must not be above the upper corner on any axis");
    }
    o.seeds.box = b;
  }
  // Each option's own values are checked whatever the placement; a placement without what it
  // needs is refused here only for a whole command line (a scene file may supply it).
  for (float v : o.rake)
    if (!std::isfinite(v)) throw CLI::ValidationError("--rake", "every number must be finite");
  for (float v : o.plane)
    if (!std::isfinite(v)) throw CLI::ValidationError("--plane", "every number must be finite");
  if (!o.rake.empty()) {
    o.seeds.rake_from = vec3_at(o.rake, 0);
    o.seeds.rake_to = vec3_at(o.rake, 3);
  }
  if (!o.plane.empty()) {
    o.seeds.plane_origin = vec3_at(o.plane, 0);
    o.seeds.plane_u = vec3_at(o.plane, 3);
    o.seeds.plane_v = vec3_at(o.plane, 6);
  }
  int nu = 0, nv = 0;
  char x = 0;
  if (std::sscanf(o.plane_resolution.c_str(), "%d%c%d", &nu, &x, &nv) != 3 || (x != 'x' && x != ',') || nu < 1 || nv < 1) {
    throw CLI::ValidationError("--plane-res", "'" + o.plane_resolution + "' is not NUxNV with positive counts");
  }
  if (std::int64_t(nu) * nv > 100'000'000) throw CLI::ValidationError("--plane-res", "more than 100 million seeds is absurd");
  o.seeds.plane_resolution = {nu, nv};
  if (whole) {
    if (o.seeds.placement == SeedPlacement::LineRake && o.rake.empty()) throw CLI::ValidationError("--rake", "--seeding line needs --rake x0,y0,z0,x1,y1,z1");
    if (o.seeds.placement == SeedPlacement::PlaneRake && o.plane.empty()) throw CLI::ValidationError("--plane", "--seeding plane needs --plane origin,u,v (9 numbers)");
    if (o.seeds.placement == SeedPlacement::File && o.seeds.file.empty()) throw CLI::ValidationError("--seed-file", "--seeding file needs --seed-file PATH");
    if (o.seeds.placement != SeedPlacement::File && o.seeds.placement != SeedPlacement::PlaneRake && o.seeds.count == 0) {
      throw CLI::ValidationError("--seeds", "must be at least 1");
    }
  }
  if (o.seeds.count > 100'000'000) throw CLI::ValidationError("--seeds", "more than 100 million seeds is absurd");
  for (const std::string& t : o.filter_texts) {
    try {
      o.filters.push_back(parse_line_filter(t));
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--filter", e.what());
    }
  }
}

}  // namespace fc
