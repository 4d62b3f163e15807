// flowcave bench edits: how long an edit of a running session takes to show, per kind, on a
// headless display (DESIGN.md, "Sessions change while they run"). Render-only edits should be
// drawn in the next frame; geometry edits rebuild on the master's worker while the renderers
// keep drawing, so the frame time during a rebuild should stay near the frame time without.
// frame_ms_during_rebuild times the frames drawn while the worker runs; frame_ms_showing the
// frame that first shows a new scene (it uploads it on every window).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench_commands.h"
#include "master/cli/scene_source.h"
#include "master/session/session.h"
#include "master/transport/frame_transport.h"
#include "renderer/display_threads.h"

namespace fc {

namespace {
struct BenchEdits {
  std::string display = "config/displays/desktop.json";
  SceneSource source;
  float scale = 0.5f;
  int runs = 5;
  std::vector<std::string> kinds{"render_only", "filter", "glyph", "reseed", "ao"};
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The edit of `kind` for run `i`: two values taken in turn, so every edit changes the scene.
nlohmann::json patch_for(const std::string& kind, int i, const SceneSpec& base) {
  const bool odd = i % 2 == 1;
  if (kind == "render_only") return {{"render", {{"colormap", odd ? "viridis" : "magma"}, {"alpha", odd ? 0.8 : 0.6}}}};
  if (kind == "filter") return {{"filters", odd ? nlohmann::json::array() : nlohmann::json::array({"length>=0.3"})}};
  if (kind == "glyph") {
    const char* shape = odd ? "circle" : "star";
    return {{"extrusion", {{"glyphs", {{"stops", {{{"value", 0}, {"glyph", {{"shape", shape}, {"vertices", 16}}}}}}}}}}};
  }
  if (kind == "reseed") return {{"seeding", {{"random_seed", base.seeding.random_seed + std::uint64_t(i) + 1}}}};
  if (kind == "ao") return {{"render", {{"ao", {{"distance", odd ? 20 : 16}}}}}};
  throw CLI::ValidationError("--kinds", "'" + kind + "' is not render_only, filter, glyph, reseed or ao");
}
}  // namespace

CommandRun add_bench_edits_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchEdits>();
  CLI::App* sub = bench.add_subcommand("edits", "Time from an edit's arrival to the first swap that shows it, per kind (render-only, filter, glyph, reseed, AO), headless");
  sub->add_option("--display", cmd->display, "display file")->capture_default_str();
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--scale", cmd->scale, "window scale")->capture_default_str()->check(CLI::Range(0.01, 4.0));
  sub->add_option("--runs", cmd->runs, "edits per kind (medians are reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--kinds", cmd->kinds, "the kinds to time")->capture_default_str();
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    BenchEdits& c = *cmd;
    const Display display = scaled_display(load_display(c.display), c.scale);
    LocalTransport transport;
    SessionOptions o = session_options_of(c.source);
    o.frames = 100'000'000;
    o.quiet = true;
    Session session(std::move(o), display, transport);
    std::vector<int> windows;
    for (std::size_t i = 0; i < display.windows.size(); ++i) windows.push_back(int(i));
    DisplayThreads threads(display, windows, session.style()->view);
    SessionFrame last;
    // One frame: made, drawn on every window and swapped; its milliseconds.
    auto frame = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      last = session.next_frame();
      threads.draw_frame(last.state, last.scene, last.style);
      session.swapped();
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (int i = 0; i < 3; ++i) frame();  // uploads and first-use compiles
    for (const std::string& kind : c.kinds) {
      std::vector<double> steady, latency, during, showing, frames_to_show;
      std::vector<ScenePipeline::StageTimes> stages;
      for (int i = 0; i < 5; ++i) steady.push_back(frame());
      for (int run = 0; run < c.runs; ++run) {
        const std::uint64_t scene_before = last.state.scene_version;
        const auto arrival = std::chrono::steady_clock::now();
        const EditOutcome e = session.edit(patch_for(kind, run, session.spec()));
        if (e.status != EditOutcome::Status::Applied) throw std::runtime_error("bench edits: " + kind + " edit refused: " + e.path + ": " + e.error);
        int frames = 0;
        for (;;) {
          const bool rebuilding = session.rebuilding();
          const double ms = frame();
          ++frames;
          const bool shown = e.rebuild ? last.state.scene_version != scene_before : last.state.style_version >= e.style_version;
          // The frame that shows a new scene uploads it: timed apart from those drawn meanwhile.
          if (shown && e.rebuild) showing.push_back(ms);
          else if (rebuilding) during.push_back(ms);
          if (shown) break;
          if (frames > 100000) throw std::runtime_error("bench edits: the " + kind + " edit was not drawn in 100000 frames");
        }
        latency.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - arrival).count());
        if (e.rebuild) stages.push_back(session.last_rebuild_times());
        frames_to_show.push_back(frames);
        for (int i = 0; i < 2; ++i) steady.push_back(frame());
      }
      nlohmann::json line{{"bench", "edits"}, {"kind", kind}, {"latency_ms", median(latency)}, {"frame_ms", median(steady)},
                          {"frames_to_show", median(frames_to_show)}, {"runs", c.runs}, {"triangles", triangle_count(*last.scene)},
                          {"window_size", {display.windows[0].size.x, display.windows[0].size.y}}};
      line["frame_ms_during_rebuild"] = during.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(during));
      line["frames_during_rebuild"] = during.size();
      if (!showing.empty()) line["frame_ms_showing"] = median(showing);
      if (!stages.empty()) {  // the rebuild's stages, medians (milliseconds)
        auto stage = [&](double ScenePipeline::StageTimes::*m) {
          std::vector<double> v;
          for (const auto& t : stages) v.push_back(t.*m);
          return median(v);
        };
        line["stage_ms"] = {{"lines", stage(&ScenePipeline::StageTimes::lines)}, {"filter", stage(&ScenePipeline::StageTimes::filter)},
                            {"ao", stage(&ScenePipeline::StageTimes::ao)}, {"meshes", stage(&ScenePipeline::StageTimes::meshes)},
                            {"table", stage(&ScenePipeline::StageTimes::table)}, {"scene", stage(&ScenePipeline::StageTimes::scene)}};
      }
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
    }
    return 0;
  };
}

}  // namespace fc
