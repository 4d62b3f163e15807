// flowcave bench implicit: the implicit flow's backward advection (gpu/implicit/implicit_flow.h)
// of the tornado on its own grid at each size asked for, with the whole box as termination
// surfaces (the paper's Fig. 1a); then frames of its volume (the first size's, painted as the
// shipped config/scenes/tornado_implicit_box.json paints it) alone and inside the transparent
// tornado tubes of bench render with MBOIT-4, beside the tube frame without it, the goal's
// yardstick. JSON lines out, the median of the runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <epoxy/gl.h>

#include "bench/bench_commands.h"
#include "bench/bench_scenes.h"
#include "bench/bench_timing.h"
#include "core/scene_style.h"
#include "gpu/implicit/implicit_flow.h"
#include "master/cli/backend_options.h"
#include "master/fields/analytic_fields.h"
#include "renderer/gl/headless_context.h"
#include "renderer/renderer.h"

namespace fc {

namespace {
struct BenchImplicit {
  std::vector<int> dims{64, 128};
  int runs = 1;
  BackendOptions backend;
  float tolerance = ImplicitParams{}.tolerance;
  bool render = true;
  std::string mean;  // a field quantity whose mean along the paths is stored too
  int width = 1920, height = 1080, frames = 5;
  int seeds = 353, max_steps = 500;  // the tubes, as bench render's
};

// The shipped Fig. 1a scene's paint: fine stripes and two dabs on the floor face, where nearly
// all of the tornado's flow comes in, faint stripes on the sides.
std::vector<SurfaceInflow> tornado_paint() {
  std::vector<SurfaceInflow> paint;
  for (std::uint8_t f = 0; f < 4; ++f)
    paint.push_back({f, inflow_pattern("stripes_v", 256, 256, f < 2 ? glm::vec4(0.95f, 0.55f, 0.25f, 0.25f) : glm::vec4(0.35f, 0.75f, 0.95f, 0.25f), 8)});
  InflowTexture floor = inflow_pattern("stripes_u", 512, 512, {0.95f, 0.55f, 0.2f, 0.7f}, 48);
  apply_stroke(floor, BrushStroke{4, {{0.5f, 0.61f}}, 0.02f, {0.3f, 0.6f, 1.f, 1.f}, PaintMode::Add, 0.9f});
  apply_stroke(floor, BrushStroke{4, {{0.47f, 0.58f}, {0.53f, 0.64f}}, 0.006f, glm::vec4(1.f), PaintMode::Add, 0.9f});
  paint.push_back({4, std::move(floor)});
  return paint;
}

void bench_implicit_render(const BenchImplicit& c, const VectorField& field, ImplicitVolume volume, const Backend& backend) {
  const auto context = HeadlessContext::create();
  Surface tubes = tube_surface(traced_lines(field, c.seeds, c.max_steps, Direction::Forward, backend), 0.004f, backend);
  const std::size_t triangles = tubes.mesh.triangle_count();
  Scene alone;
  alone.version = 1;
  alone.implicit = std::move(volume);
  alone.inflow = tornado_paint();
  alone.volume_look.density = 5.f;
  Scene scene = alone;
  scene.surfaces.push_back(std::move(tubes));
  const auto shared = std::make_shared<const Scene>(std::move(scene));
  const View framed = framing_view(bounds_of(*shared), c.width, c.height);
  Renderer renderer;
  renderer.set_scene(shared);
  auto frame_ms = [&](const View& v) {
    const auto [median, min] = time_runs(c.frames, [&] {
      renderer.draw(v);
      glFinish();
    });
    return std::pair{median * 1e3, min * 1e3};
  };
  View v = framed;
  v.transparency = View::Transparency::Mboit;
  v.moments = 4;
  // The yardstick: the tube frame without the volume.
  SceneStyle tubes_only = style_of(*shared, RenderStyle{}, 2);
  tubes_only.volume_look.density = 0.f;
  renderer.set_style(tubes_only);
  const auto [tube_ms, tube_min] = frame_ms(v);
  auto row = [&](bool tubes_drawn, bool volume_drawn, double median, double min) {
    return nlohmann::json{{"bench", "implicit_render"}, {"width", c.width}, {"height", c.height}, {"dims", shared->implicit->dims.x},
                          {"tubes", tubes_drawn}, {"volume", volume_drawn}, {"triangles", tubes_drawn ? triangles : 0}, {"transparency", tubes_drawn ? "mboit4" : "volume pass"},
                          {"median_ms", median}, {"min_ms", min}, {"over_tube_frame", median / tube_ms}, {"frames", c.frames},
                          {"renderer", context->info().renderer}};
  };
  std::printf("%s\n", row(true, false, tube_ms, tube_min).dump().c_str());
  {
    Renderer volume_only;  // no transparent geometry: the volume's own pass
    volume_only.set_scene(std::make_shared<const Scene>(std::move(alone)));
    const auto [median, min] = time_runs(c.frames, [&] {
      volume_only.draw(v);
      glFinish();
    });
    std::printf("%s\n", row(false, true, median * 1e3, min * 1e3).dump().c_str());
  }
  renderer.set_style(style_of(*shared, RenderStyle{}, 3));
  const auto [median, min] = frame_ms(v);
  nlohmann::json both = row(true, true, median, min);
  // Against exact transparency (the volume marched between the peeled layers).
  View exact = v;
  exact.transparency = View::Transparency::Exact;
  const auto [rmse, worst] = image_error(renderer.render(v), renderer.render(exact));
  both["rmse_vs_exact"] = rmse;
  both["max_error_vs_exact"] = worst;
  std::printf("%s\n", both.dump().c_str());
  std::fflush(stdout);
}
}  // namespace

CommandRun add_bench_implicit_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchImplicit>();
  CLI::App* sub = bench.add_subcommand("implicit", "Time the implicit flow's backward advection of the tornado (whole box as inflow) at each grid size");
  sub->add_option("--dims", cmd->dims, "grid sizes (samples per axis; the field and the samples share the grid)")->capture_default_str()->check(CLI::Range(2, 512));
  sub->add_option("--runs", cmd->runs, "timed runs per size (the median is reported; no warm-up: one run is long enough)")->capture_default_str()->check(CLI::Range(1, 100));
  add_backend_options(*sub, cmd->backend);
  sub->add_option("--tolerance", cmd->tolerance, "RK45 tolerance, cells")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--mean", cmd->mean, "also store the mean of velocity_magnitude, vorticity_magnitude or normalized_helicity along each path")
      ->check(CLI::IsMember({"velocity_magnitude", "vorticity_magnitude", "normalized_helicity"}));
  sub->add_option("--render", cmd->render, "also time frames of the first size's volume (headless)")->capture_default_str();
  sub->add_option("--width", cmd->width, "frame width")->capture_default_str()->check(CLI::Range(16, 8192));
  sub->add_option("--height", cmd->height, "frame height")->capture_default_str()->check(CLI::Range(16, 8192));
  sub->add_option("--frames", cmd->frames, "timed frames per row (the median is reported, after one warm-up)")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--seeds", cmd->seeds, "tornado tubes: streamlines")->capture_default_str()->check(CLI::Range(1, 1000000));
  sub->add_option("--max-steps", cmd->max_steps, "tornado tubes: steps per line")->capture_default_str()->check(CLI::Range(1, 100000));
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    const BenchImplicit& c = *cmd;
    const Backend backend = open_backend(c.backend);
    std::optional<ImplicitVolume> first;
    for (int n : c.dims) {
      const VectorField field = tornado_field(glm::ivec3(n));
      ImplicitParams p;
      for (std::uint8_t f = 0; f < 6; ++f) p.surfaces.push_back(TerminationSurface{SurfaceKind::Face, f, f});
      p.tolerance = c.tolerance;
      p.mean = c.mean;
      std::vector<double> secs;
      std::size_t terminated = 0, samples = 0;
      for (int r = 0; r < c.runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const ImplicitVolume vol = compute_implicit_flow(field, p, backend);
        secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        samples = vol.samples();
        terminated = std::size_t(std::count(vol.flag.begin(), vol.flag.end(), std::uint8_t(ImplicitFlag::Terminated)));
        if (!first && c.render) first = vol;  // the first size's volume is drawn
      }
      std::sort(secs.begin(), secs.end());
      const double median = secs.size() % 2 ? secs[secs.size() / 2] : 0.5 * (secs[secs.size() / 2 - 1] + secs[secs.size() / 2]);
      std::printf("%s\n", nlohmann::json{{"bench", "implicit_advection"},
                                         {"dims", n},
                                         {"samples", samples},
                                         {"seconds", median},
                                         {"samples_per_s", double(samples) / median},
                                         {"threads", backend.threads()}, {"backend", backend.name()}, {"device", backend.device()},
                                         {"simd", backend.avx2() ? "avx2" : "off"},
                                         {"runs", c.runs},
                                         {"tolerance", c.tolerance},
                                         {"mean", c.mean.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.mean)},
                                         {"terminated", double(terminated) / double(samples)}}
                              .dump()
                              .c_str());
      std::fflush(stdout);
    }
    if (c.render) bench_implicit_render(c, tornado_field(glm::ivec3(c.dims[0])), std::move(*first), backend);
    return 0;
  };
}

}  // namespace fc
