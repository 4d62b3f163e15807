// flowcave bench channels: frame time of a display as its eye views grow: 1 (one wall, mono),
// 2 (one wall, stereo), 4 (two walls) and 8 (the 4-sided CAVE in stereo), then every window in
// the display's own stereo mode (a mono wall's tiles), headless, one thread per window.
// Per-channel cost staying flat means the cost grows linearly in N. Each row also says how many
// of the scene's surface triangles a channel drew on average after culling its chunks.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/bench_timing.h"
#include "bench/bench_commands.h"
#include "master/cli/scene_source.h"
#include "master/session/session.h"
#include "master/transport/frame_transport.h"
#include "renderer/channel_frustum.h"
#include "renderer/display_threads.h"
#include "renderer/gl/headless_context.h"

namespace fc {

namespace {
struct BenchChannels {
  std::string display = "config/displays/cave4.json";
  SceneSource source;
  float scale = 0.5f;
  int runs = 5;
};
}  // namespace

CommandRun add_bench_channels_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchChannels>();
  CLI::App* sub = bench.add_subcommand("channels", "Time a CAVE's frame (headless) with 1, 2, 4 and 8 eye views");
  sub->add_option("--display", cmd->display, "display with at least two windows (a CAVE)")->capture_default_str();
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--scale", cmd->scale, "window scale (0.5: 512x512 CAVE walls)")->capture_default_str()->check(CLI::Range(0.01, 4.0));
  sub->add_option("--runs", cmd->runs, "timed frames (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    BenchChannels& c = *cmd;
    Display display = scaled_display(load_display(c.display), c.scale);
    if (display.windows.size() < 2) throw std::runtime_error(c.display + ": bench channels needs a display of at least two windows");
    SessionOptions o = session_options_of(c.source);
    o.frames = 100'000'000;
    o.quiet = true;
    LocalTransport transport;
    Session session(std::move(o), display, transport);
    const StereoMode own = display.stereo.mode, stereo = own == StereoMode::Mono ? StereoMode::QuadBuffer : own;
    struct Case {
      std::vector<int> windows;
      StereoMode stereo;
    };
    std::vector<int> all;
    for (std::size_t i = 0; i < display.windows.size(); ++i) all.push_back(int(i));
    double first_per_channel = 0.0;
    std::vector<Case> cases{Case{{0}, StereoMode::Mono}, Case{{0}, stereo}, Case{{0, 1}, stereo}, Case{all, stereo}};
    if (own != stereo) cases.push_back(Case{all, own});
    for (const Case& k : cases) {
      display.stereo.mode = k.stereo;
      DisplayThreads threads(display, k.windows, session.style()->view);
      int channels = 0;
      for (int w : k.windows) channels += int(eye_views_of(display, w).size());
      const double median = time_runs(c.runs, [&] {
                              const SessionFrame f = session.next_frame();
                              threads.draw_frame(f.state, f.scene, f.style);
                              session.swapped();
                            }).first * 1e3;
      const double per_channel = median / channels;
      if (first_per_channel == 0.0) first_per_channel = per_channel;
      // The last frame's swaps: one per window.
      const std::vector<SwapRecord> swaps = threads.swaps();
      std::uint64_t drawn = 0;
      for (std::size_t i = swaps.size() - k.windows.size(); i < swaps.size(); ++i) drawn += swaps[i].triangles;
      const std::size_t triangles = triangle_count(*session.scene());
      const double drawn_per_channel = double(drawn) / channels;
      std::printf("%s\n", nlohmann::json{{"bench", "channels"}, {"display", c.display}, {"channels", channels}, {"windows", k.windows.size()},
                                         {"window_size", {display.windows[0].size.x, display.windows[0].size.y}},
                                         {"stereo", name_of(k.stereo)}, {"triangles", triangles}, {"triangles_per_channel", drawn_per_channel},
                                         {"share_of_triangles_per_channel", triangles ? drawn_per_channel / double(triangles) : 0.0},
                                         {"median_frame_ms", median}, {"per_channel_ms", per_channel}, {"per_channel_over_one", per_channel / first_per_channel}}
                              .dump()
                              .c_str());
    }
    return 0;
  };
}

}  // namespace fc
