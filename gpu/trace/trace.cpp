#include "gpu/trace/trace.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "gpu/trace/trace_cpu.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/trace_cuda.h"
#endif

namespace fc {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("trace: " + what);
}

TraceConfig resolve(const VectorField& f, const TraceParams& p) {
  require(std::isfinite(p.step) && p.step > 0.f, "step must be positive, got " + std::to_string(p.step));
  require(p.max_steps > 0, "max_steps must be positive, got " + std::to_string(p.max_steps));
  require(p.max_steps <= 1'000'000, "max_steps " + std::to_string(p.max_steps) + " is absurd (limit 1000000)");
  require(p.max_length > 0.f, "max_length must be positive");
  require(p.min_speed >= 0.f, "min_speed must not be negative");
  const float unit = p.step_unit == StepUnit::Cell ? std::min({f.spacing.x, f.spacing.y, f.spacing.z}) : 1.f;
  TraceConfig c;
  c.integrator = p.integrator;
  c.h = p.step * unit;
  c.max_length = p.max_length;
  c.min_speed = p.min_speed;
  c.max_steps = p.max_steps;
  if (p.integrator == Integrator::Rk45) {
    require(p.tolerance > 0.f, "tolerance must be positive");
    require(p.min_step > 0.f && p.min_step <= p.max_step, "need 0 < min_step <= max_step");
    c.h_min = p.min_step * unit;
    c.h_max = p.max_step * unit;
    c.tolerance = p.tolerance * unit;
    c.h = std::clamp(c.h, c.h_min, c.h_max);
  }
  c.frame = p.frame;
  if (p.integrator == Integrator::Rk45 && p.frame != FrameMode::None) c.frame = FrameMode::Companion;
  if (c.frame == FrameMode::Companion) {
    require(p.frame_offset > 0.f, "frame_offset must be positive");
    c.offset = p.frame_offset * unit;
  }
  return c;
}

}  // namespace

TraceResult trace_lines(const VectorField& field, const std::vector<glm::vec3>& seeds,
                        const TraceParams& params, const Backend& backend,
                        const ProgressFn& progress, TraceForm form) {
  validate(field, /*allow_non_finite=*/true);
  const TraceConfig config = resolve(field, params);
  const std::int64_t n = std::int64_t(seeds.size());
  const bool two_sided = params.direction == Direction::Both;
  const std::int64_t capacity = two_sided ? 2 * std::int64_t(params.max_steps) + 1 : params.max_steps + 1;
  const int mid = params.direction == Direction::Forward ? 0 : params.max_steps;

  // Seeds go in batches whose slots fit in about 512 MiB; slots are left uninitialized, so
  // only the pages a line touches are ever committed.
  const bool frames = params.frame != FrameMode::None;
  const std::int64_t bytes_per_seed = capacity * std::int64_t(sizeof(glm::vec3)) * (frames ? 2 : 1);
  const std::int64_t batch = std::max<std::int64_t>(1, (std::int64_t(512) << 20) / bytes_per_seed);
  const std::size_t slot_points = std::size_t(std::min(n, batch)) * std::size_t(capacity);
  std::unique_ptr<glm::vec3[]> positions(new glm::vec3[slot_points]);
  std::unique_ptr<glm::vec3[]> normals(frames ? new glm::vec3[slot_points] : nullptr);
  std::vector<std::int32_t> first(std::min(n, batch)), count(std::min(n, batch));
  std::vector<LineEnds> ends(std::min(n, batch));
  const SlotView slots{positions.get(), normals.get(), capacity, mid, first.data(), count.data(), ends.data()};

  TraceResult out;
  LineSet& lines = out.lines;
  // One batch: traced into the slots, then the lines of at least two points compacted (count,
  // scan, write) in seed order. On the CUDA backend the slots live on the device and only the
  // kept lines come back.
  auto trace_batch = [&](CudaContext* cuda, std::int64_t b0, std::int64_t bn) {
    ProgressFn batch_progress;
    if (progress) batch_progress = [&](std::int64_t done, std::int64_t) { progress(b0 + done, n); };
#if FLOWCAVE_HAS_CUDA
    if (cuda) trace_seeds_cuda(*cuda, field, config, params.direction, seeds.data() + b0, bn, capacity, mid, frames, first.data(), count.data(), ends.data());
#endif
    if (!cuda) trace_seeds_cpu(backend, view(field), config, params.direction, seeds.data() + b0, bn, slots, batch_progress, form);
    const std::size_t line0 = out.seed_of_line.size();
    std::vector<std::uint32_t> kept_counts;
    std::vector<std::int64_t> kept_slot;
    for (std::int64_t i = 0; i < bn; ++i) {
      if (count[i] >= 2) {
        out.seed_of_line.push_back(std::uint32_t(b0 + i));
        out.ends.push_back(ends[i]);
        kept_counts.push_back(std::uint32_t(count[i]));
        kept_slot.push_back(i * capacity + first[i]);
      } else if (count[i] == 0) {
        ++out.seeds_outside;
      } else {
        ++out.seeds_stationary;
      }
    }
    std::vector<std::uint32_t> local(kept_counts.size() + 1);
    const std::uint64_t added = exclusive_scan(kept_counts.data(), kept_counts.size(), local.data());
    const std::uint64_t base = lines.positions.size();
    if (base + added > 0xffffffffull) throw std::length_error("trace: more than 2^32 vertices");
    lines.positions.resize(base + added);
    if (frames) lines.normals.resize(base + added);
    for (std::size_t l = 1; l < local.size(); ++l) lines.offsets.push_back(std::uint32_t(base + local[l]));
#if FLOWCAVE_HAS_CUDA
    if (cuda) gather_lines_cuda(*cuda, kept_slot.data(), local.data(), kept_counts.size(), lines.positions.data() + base, frames ? lines.normals.data() + base : nullptr);
#endif
    if (!cuda) {
      const std::uint32_t* offs = lines.offsets.data() + line0;
      const std::int64_t* from = kept_slot.data();
      glm::vec3* dst_p = lines.positions.data();
      glm::vec3* dst_n = frames ? lines.normals.data() : nullptr;
      const glm::vec3* src_p = positions.get();
      const glm::vec3* src_n = normals.get();
      parallel_for(backend, std::int64_t(kept_counts.size()), 64, [=](std::int64_t l) {
        const std::uint32_t size = offs[l + 1] - offs[l];
        std::copy(src_p + from[l], src_p + from[l] + size, dst_p + offs[l]);
        if (dst_n) std::copy(src_n + from[l], src_n + from[l] + size, dst_n + offs[l]);
      });
    }
  };
  for (std::int64_t b0 = 0; b0 < n; b0 += batch) {
    const std::int64_t bn = std::min(batch, n - b0);
    const std::size_t outside_before = out.seeds_outside, stationary_before = out.seeds_stationary;
    const std::size_t lines_before = out.seed_of_line.size(), points_before = lines.positions.size();
    auto on_cuda = [&](CudaContext& cuda) {
      try {
        trace_batch(&cuda, b0, bn);
      } catch (const CudaError&) {  // undo the batch's part so that the CPU can trace it again
        out.seed_of_line.resize(lines_before);
        out.ends.resize(lines_before);
        lines.offsets.resize(lines_before + 1);
        lines.positions.resize(points_before);
        if (frames) lines.normals.resize(points_before);
        out.seeds_outside = outside_before;
        out.seeds_stationary = stationary_before;
        throw;
      }
    };
    run_stage(backend, "tracing", on_cuda, [&] { trace_batch(nullptr, b0, bn); });
  }
  return out;
}

}  // namespace fc
