#include "gpu/implicit/implicit_flow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gpu/attributes/curve_attributes.h"
#include "gpu/attributes/curve_attributes_kernels.h"
#include "gpu/implicit/implicit_lanes_avx2.h"

#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/implicit_cuda.h"
#endif

namespace fc {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("implicit flow: " + what);
}

void check_surface(const TerminationSurface& m, std::size_t k) {
  const std::string at = "surface " + std::to_string(k) + ": ";
  auto finite = [](glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  require(m.id < kNoSurface, at + "id must be below 255");
  switch (m.kind) {
    case SurfaceKind::Face: require(m.face < 6, at + "a box face is 0..5"); break;
    case SurfaceKind::Rectangle:
      require(finite(m.origin) && finite(m.edge_u) && finite(m.edge_v), at + "the rectangle needs finite corner and edges");
      require(glm::length(glm::cross(m.edge_u, m.edge_v)) > 0.f, at + "the rectangle's edges must not be parallel or zero");
      break;
    case SurfaceKind::Disc:
      require(finite(m.centre) && finite(m.normal) && glm::length(m.normal) > 0.f, at + "the disc needs a centre and a non-zero normal");
      require(m.radius > 0.f && std::isfinite(m.radius), at + "radius must be positive");
      break;
    case SurfaceKind::Sphere:
      require(finite(m.centre) && m.radius > 0.f && std::isfinite(m.radius), at + "the sphere needs a centre and a positive radius");
      break;
    case SurfaceKind::Cylinder:
      require(finite(m.centre) && finite(m.axis) && glm::length(m.axis) > 0.f, at + "the cylinder needs a base and a non-zero axis");
      require(m.radius > 0.f && std::isfinite(m.radius), at + "radius must be positive");
      break;
  }
}
}  // namespace

std::vector<float> path_mean_scalar(const VectorField& field, const std::string& name, const Backend& backend) {
  const int which = int(std::find(std::begin(kPathMeanScalars), std::end(kPathMeanScalars), name) - std::begin(kPathMeanScalars));
  require(which < int(std::size(kPathMeanScalars)), "mean: unknown scalar \"" + name + "\" (velocity_magnitude, vorticity_magnitude or normalized_helicity)");
  const VectorField curl = curl_field(field, backend);
  const FieldView f = view(field), w = view(curl);
  const std::size_t nx = std::size_t(field.dims.x), ny = std::size_t(field.dims.y);
  std::vector<float> s(field.samples.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const glm::vec3 at = field.origin + field.spacing * glm::vec3(float(i % nx), float(i / nx % ny), float(i / (nx * ny)));
    float q[3];  // speed, vorticity, helicity at the grid point, as the line attributes compute them
    field_attributes_at(f, w, at, q[0], q[1], q[2]);
    s[i] = q[which];
  }
  return s;
}

SampleGrid implicit_grid(const VectorField& f, const ImplicitParams& p) {
  if (p.dims == glm::ivec3(0)) {
    require(!p.box, "a grid box needs its dims");
    return {f.dims, f.origin, f.spacing};
  }
  require(p.dims.x >= 2 && p.dims.y >= 2 && p.dims.z >= 2, "the grid needs at least 2 samples per axis");
  require(std::size_t(p.dims.x) * std::size_t(p.dims.y) * std::size_t(p.dims.z) <= kMaxImplicitSamples,
          "a grid of " + std::to_string(p.dims.x) + "x" + std::to_string(p.dims.y) + "x" + std::to_string(p.dims.z) + " samples is over the limit of 2^28");
  glm::vec3 lo = f.origin, hi = f.origin + f.spacing * glm::vec3(f.dims - 1);
  if (p.box) lo = {(*p.box)[0], (*p.box)[1], (*p.box)[2]}, hi = {(*p.box)[3], (*p.box)[4], (*p.box)[5]};
  require(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z, "the grid box's lower corner must be below its upper one");
  return {p.dims, lo, (hi - lo) / glm::vec3(p.dims - 1)};
}

ImplicitConfig resolve_implicit(const VectorField& f, const ImplicitParams& p) {
  require(std::isfinite(p.step) && p.step > 0.f, "step must be positive");
  require(p.min_step > 0.f && p.min_step <= p.max_step && std::isfinite(p.max_step), "need 0 < min_step <= max_step");
  require(p.tolerance > 0.f && std::isfinite(p.tolerance), "tolerance must be positive");
  require(p.max_steps > 0 && p.max_steps <= 1'000'000, "max_steps must be in 1..1000000");
  require(p.max_time >= 0.f && std::isfinite(p.max_time), "max_time must not be negative (0: the default)");
  require(p.min_speed >= 0.f, "min_speed must not be negative");
  require(!p.surfaces.empty(), "no termination surface: every sample would run to the time limit");
  for (std::size_t k = 0; k < p.surfaces.size(); ++k) check_surface(p.surfaces[k], k);
  const bool other = std::any_of(p.surfaces.begin(), p.surfaces.end(), [](const TerminationSurface& m) { return m.kind != SurfaceKind::Face; });
  const float unit = std::min({f.spacing.x, f.spacing.y, f.spacing.z});
  ImplicitConfig c;
  c.h_min = p.min_step * unit;
  c.h_max = p.max_step * unit;
  c.h = std::clamp(p.step * unit, c.h_min, c.h_max);
  c.tolerance = p.tolerance * unit;
  c.max_steps = p.max_steps;
  c.other_surfaces = other;
  c.min_speed = p.min_speed;
  c.max_time = p.max_time;
  if (c.max_time == 0.f) {  // four crossings of the box at the field's mean speed
    double sum = 0.0;
    std::size_t n = 0;
    for (const glm::vec3& v : f.samples)
      if (const float s = glm::length(v); std::isfinite(s)) sum += s, ++n;
    const double mean = n ? sum / double(n) : 0.0;
    const float diagonal = glm::length(f.spacing * glm::vec3(f.dims - 1));
    c.max_time = mean > 0.0 ? float(4.0 * diagonal / mean) : 3.4e38f;
  }
  return c;
}

ImplicitVolume compute_implicit_flow(const VectorField& field, const ImplicitParams& params, const Backend& backend, const ProgressFn& progress,
                                     const std::vector<float>& file_scalar) {
  validate(field, /*allow_non_finite=*/true);
  ImplicitConfig config = resolve_implicit(field, params);
  const SampleGrid grid = implicit_grid(field, params);
  ImplicitVolume out;
  out.dims = grid.dims;
  out.origin = grid.origin;
  out.spacing = grid.spacing;
  const std::size_t n = out.samples();
  require(n <= kMaxImplicitSamples, "the field's grid has more than 2^28 samples: give the implicit grid's dims");
  out.surface.resize(n);
  out.flag.resize(n);
  out.u.resize(n);
  out.v.resize(n);
  out.time.resize(n);
  if (params.max_speed) out.max_speed.resize(n);
  std::vector<float> mean_of;  // the scalar on the field's grid
  if (!params.mean.empty()) {
    if (is_field_quantity(params.mean)) {
      mean_of = path_mean_scalar(field, params.mean, backend);
    } else {
      require(!file_scalar.empty(), "mean: \"" + params.mean + "\" is not velocity_magnitude, vorticity_magnitude or normalized_helicity, and no array of that name came with the field");
      require(file_scalar.size() == field.samples.size(), "mean: the array \"" + params.mean + "\" has " + std::to_string(file_scalar.size()) +
                                                              " values for " + std::to_string(field.samples.size()) + " field samples");
      mean_of = file_scalar;
    }
    config.mean_of = mean_of.data();
    out.mean_of = params.mean;
    out.mean.resize(n);
  }
  const FieldView f = view(field);
  std::vector<TerminationSurface> unit = params.surfaces;  // the kernels take a disc's normal as a unit vector
  for (TerminationSurface& m : unit)
    if (m.kind == SurfaceKind::Disc) m.normal = glm::normalize(m.normal);
  const TerminationSurface* surfaces = unit.data();
  const int count = int(params.surfaces.size());
  const ImplicitArrays arrays{out.surface.data(), out.flag.data(), out.u.data(), out.v.data(), out.time.data(),
                              params.max_speed ? out.max_speed.data() : nullptr, mean_of.empty() ? nullptr : out.mean.data()};
#if FLOWCAVE_HAS_CUDA
  if (run_stage(
          backend, "the implicit flow's advection",
          [&](CudaContext& cuda) {
            if (progress) progress(0, std::int64_t(n));
            advect_samples_cuda(cuda, field, config, surfaces, count, grid, arrays);
            if (progress) progress(std::int64_t(n), std::int64_t(n));
            return true;
          },
          [] { return false; }))
    return out;
#endif
#if FLOWCAVE_HAS_AVX2_LANES
  if (backend.avx2()) {
    backend.pool().run(
        std::int64_t(n), 512, [=](std::int64_t begin, std::int64_t end) { avx2::advect_range(f, config, surfaces, count, grid, arrays, begin, end); },
        progress);
    return out;
  }
#endif
  // Each task keeps kLanes paths in flight, refilling a lane from its range as its path ends.
  constexpr int kLanes = 8;
  backend.pool().run(
      std::int64_t(n), 512,
      [=](std::int64_t begin, std::int64_t end) {
        ImplicitLane lanes[kLanes];
        std::int64_t index[kLanes];
        std::int64_t next = begin;
        auto refill = [&](int j) {
          index[j] = next_path(f, config, surfaces, count, grid, arrays, next, end, lanes[j]);
          lanes[j].done = index[j] < 0;
        };
        for (int j = 0; j < kLanes; ++j) refill(j);
        for (;;) {
          bool any = false;
          for (int j = 0; j < kLanes; ++j) any |= index[j] >= 0;
          if (!any) return;
          advance_lanes<kLanes>(f, config, surfaces, count, lanes);
          for (int j = 0; j < kLanes; ++j)
            if (index[j] >= 0 && lanes[j].done) {
              store_sample(arrays, index[j], lanes[j].result);
              refill(j);
            }
        }
      },
      progress);
  return out;
}

}  // namespace fc
