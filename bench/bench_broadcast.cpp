// flowcave bench broadcast (under mpirun): how fast a scene image reaches every rank (raw and
// LZ4-compressed) against the host's memory-copy bandwidth, how long the per-frame state
// broadcast plus the swap barrier takes, and how much CPU a rank uses while it waits.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/serialize.h"
#include "bench/bench_timing.h"
#include "bench/bench_commands.h"
#include "master/cli/scene_source.h"
#include "master/transport/frame_transport.h"
#include "master/transport/mpi_session.h"

namespace fc {

namespace {
struct BenchBroadcast {
  std::vector<int> sizes_mb{10, 100, 500};
  int runs = 3;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

CommandRun add_bench_broadcast_command(CLI::App& bench) {
  auto cmd = std::make_shared<BenchBroadcast>();
  CLI::App* sub = bench.add_subcommand("broadcast", "Under mpirun: scene broadcast bandwidth, per-frame state + barrier, idle CPU of waiting ranks");
  sub->add_option("--sizes", cmd->sizes_mb, "scene sizes in MB")->capture_default_str();
  sub->add_option("--runs", cmd->runs, "timed broadcasts per size (the median is reported)")->capture_default_str()->check(CLI::Range(1, 100));
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    const std::unique_ptr<MpiSession> mpi = MpiSession::start_if_launched();
    if (!mpi) throw std::runtime_error("bench broadcast runs under MPI: mpirun -np N flowcave bench broadcast");
    mpi->check_same_build(flowcave_identity());
    const bool master = mpi->rank() == 0;
    // A real scene's bytes (the tornado tubes), repeated up to each size: as compressible as the
    // geometry that is broadcast.
    std::vector<std::byte> pattern;
    if (master) {
      SceneSource source;
      source.cache = "none";
      source.mesh.trace.seeds.count = 353;
      pattern = serialize(*build_scene(source, Backend::cpu(0)).scene);
      // The host's memory-copy bandwidth, for comparison.
      std::vector<std::byte> a(std::size_t(200) << 20, std::byte{1}), b(a.size());
      const double s = time_runs(3, [&] { std::memcpy(b.data(), a.data(), a.size()); }).first;
      std::printf("%s\n", nlohmann::json{{"bench", "memcpy_bandwidth"}, {"mb_per_s", double(a.size()) / 1e6 / s}}.dump().c_str());
    }
    for (int mb : cmd->sizes_mb) {
      for (bool compress : {false, true}) {
        std::vector<std::byte> bytes;
        if (master) {
          bytes.resize(std::size_t(mb) << 20);
          for (std::size_t at = 0; at < bytes.size(); at += pattern.size())
            std::memcpy(bytes.data() + at, pattern.data(), std::min(pattern.size(), bytes.size() - at));
        }
        // As the scene travels (broadcast_view: readable on every rank, what the renderers
        // deserialize from), and copied into each rank's own memory (broadcast).
        std::vector<double> secs, copied;
        std::uint64_t sum = 0;
        for (int r = 0; r < cmd->runs; ++r) {
          mpi->barrier();
          auto t0 = std::chrono::steady_clock::now();
          const std::span<const std::byte> view = mpi->broadcast_view(bytes, compress);
          mpi->barrier();  // every rank can read it
          secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          if (view.size() != (std::size_t(mb) << 20)) mpi->abort("broadcast arrived with the wrong size");
          sum += std::uint64_t(view[view.size() / 2]);
          std::vector<std::byte> copy = master ? bytes : std::vector<std::byte>(std::size_t(mb) << 20);  // mapped, as after a first scene
          mpi->barrier();
          t0 = std::chrono::steady_clock::now();
          mpi->broadcast(copy, compress);
          mpi->barrier();
          copied.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(secs.begin(), secs.end());
        std::sort(copied.begin(), copied.end());
        const double s = secs[secs.size() / 2], c = copied[copied.size() / 2];
        if (master) {
          std::printf("%s\n", nlohmann::json{{"bench", "broadcast"}, {"ranks", mpi->size()}, {"scene_mb", mb}, {"compressed", compress},
                                             {"seconds", s}, {"mb_per_s", double(std::size_t(mb) << 20) / 1e6 / s},
                                             {"seconds_copied_out", c}, {"mb_per_s_copied_out", double(std::size_t(mb) << 20) / 1e6 / c},
                                             {"checksum_byte", sum}}.dump().c_str());
        }
      }
    }
    // The per-frame state and the swap barrier.
    FrameMessage message;
    std::vector<double> us;
    for (int i = 0; i < 400; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      mpi->broadcast_raw(&message, sizeof message);
      mpi->barrier();
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(us.begin(), us.end());
    // Idle: the master holds the next frame back for a second; the others wait for it.
    mpi->barrier();
    const double cpu0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    if (master) std::this_thread::sleep_for(std::chrono::seconds(1));
    mpi->broadcast_raw(&message, sizeof message);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double idle_percent = 100.0 * (cpu_seconds() - cpu0) / wall;
    const std::vector<std::string> idle = mpi->gather(std::to_string(idle_percent));
    if (master) {
      nlohmann::json per_rank = nlohmann::json::array();
      for (std::size_t r = 1; r < idle.size(); ++r) per_rank.push_back(std::stod(idle[r]));
      std::printf("%s\n", nlohmann::json{{"bench", "frame_state"}, {"ranks", mpi->size()}, {"frame_state_us", us[us.size() / 2]},
                                         {"frame_state_p99_us", us[us.size() * 99 / 100]}, {"idle_cpu_percent_per_waiting_rank", per_rank}}
                              .dump()
                              .c_str());
    }
    return 0;
  };
}

}  // namespace fc
