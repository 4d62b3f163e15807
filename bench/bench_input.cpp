// flowcave bench input: tracking latency on a display, headless. A thread plays the tracker,
// sending DTrack packets to the session's UDP port at the tracker's rate (ts2 with a reported
// latency); every frame reads what arrived, navigates and renders. Reported: DTrack's own
// latency as the packets state it, and the time from a packet's arrival (when the master read
// it) to the swap of the frame that used it, both as median and 99th percentile.
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/bench_commands.h"
#include "master/session/session.h"
#include "master/transport/frame_transport.h"
#include "master/cli/scene_source.h"
#include "master/input/dtrack.h"
#include "renderer/display_threads.h"

namespace fc {

namespace {
struct BenchInput {
  std::string display = "config/displays/cave4_tracked.json";
  SceneSource source;
  float scale = 0.25f;
  int frames = 300;
  double rate = 60.0;        // tracker packets per second
  int reported_us = 4500;    // the latency the tracker states in ts2
};
}  // namespace

CommandRun add_bench_input_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchInput>();
  CLI::App* sub = bench.add_subcommand("input", "Tracking latency: DTrack's stated latency and packet arrival to swap (median, p99), headless");
  sub->add_option("--display", cmd->display, "display with a \"dtrack\" input")->capture_default_str();
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--scale", cmd->scale, "window scale")->capture_default_str()->check(CLI::Range(0.01, 4.0));
  sub->add_option("--frames", cmd->frames, "frames to render")->capture_default_str()->check(CLI::Range(10, 100000));
  sub->add_option("--rate", cmd->rate, "tracker packets per second")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
  sub->add_option("--reported-latency-us", cmd->reported_us, "latency the simulated tracker states in ts2")->capture_default_str();
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    BenchInput& c = *cmd;
    Display display = scaled_display(load_display(c.display), c.scale);
    if (!display.input.dtrack) throw std::runtime_error(c.display + ": bench input needs a display with a \"dtrack\" input");
    SessionOptions o = session_options_of(c.source);
    o.windows = true;  // the real-time clock of a session on screen, headless here
    o.frames = c.frames;
    o.input.tracker_port = 0;  // a free port: the bench plays the tracker
    o.quiet = true;
    LocalTransport transport;
    Session session(std::move(o), display, transport);
    RunNavigation& navigation = *session.navigation();
    std::vector<int> windows;
    for (std::size_t i = 0; i < display.windows.size(); ++i) windows.push_back(int(i));
    DisplayThreads threads(display, windows, session.style()->view);
    const int port = navigation.session()->tracker_port();
    std::atomic<bool> stop{false};
    std::thread tracker([&] {
      const auto start = std::chrono::steady_clock::now();
      for (std::uint64_t n = 0; !stop; ++n) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(double(n) / c.rate));
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char packet[256];
        std::snprintf(packet, sizeof packet, "fr %llu\nts2 %lld %lld %d\n6d 1 [%d 1.000][%.1f 0 1700][1 0 0 0 1 0 0 0 1]\n", static_cast<unsigned long long>(n),
                      static_cast<long long>(t), static_cast<long long>((t - std::floor(t)) * 1e6), c.reported_us, display.input.dtrack->head_body,
                      100.0 * std::sin(t));
        send_udp_to_localhost(port, packet);
      }
    });
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      const SessionFrame f = session.next_frame();
      if (f.stop) break;
      threads.draw_frame(f.state, f.scene, f.style);
      session.swapped();
    }
    stop = true;
    tracker.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto [t50, t99] = median_and_p99(navigation.latencies().tracker);
    const auto [s50, s99] = median_and_p99(navigation.latencies().packet_to_swap);
    const InputStats& stats = navigation.session()->stats();
    int eye_views = 0;
    for (int w : windows) eye_views += int(eye_views_of(display, w).size());
    std::printf("%s\n", nlohmann::json{{"bench", "input"}, {"display", c.display}, {"eye_views", eye_views}, {"frames", c.frames},
                                       {"frame_ms", seconds / c.frames * 1e3}, {"tracker_rate", c.rate}, {"tracker_packets", stats.tracker_packets},
                                       {"tracker_dropped", stats.tracker_dropped}, {"frames_with_packets", navigation.latencies().packet_to_swap.size()},
                                       {"dtrack_latency_ms", {{"median", t50 * 1e3}, {"p99", t99 * 1e3}}},
                                       {"packet_to_swap_ms", {{"median", s50 * 1e3}, {"p99", s99 * 1e3}}}}
                            .dump()
                            .c_str());
    return 0;
  };
}

}  // namespace fc
