#include "master/transport/frame_transport.h"

#include <chrono>
#include <cstdio>

#include "core/serialize.h"
#include "master/transport/mpi_session.h"

namespace fc {

bool MpiTransport::is_master() const { return mpi_.rank() == 0; }

void MpiTransport::broadcast_scene(std::shared_ptr<const Scene>& scene, double first_wait) {
  std::vector<std::byte> bytes;
  if (is_master()) bytes = serialize(*scene);
  const auto t0 = std::chrono::steady_clock::now();
  const std::span<const std::byte> view =
      mpi_.broadcast_view(bytes, compress_, {first_wait, "the scene"}, {timeouts_.first_frame, "the rest of the scene"});
  if (!is_master()) {
    scene = std::make_shared<const Scene>(deserialize_scene(view));  // checked: a garbled image is an error, not a scene
  } else {
    std::fprintf(stderr, "flowcave: broadcast scene version %llu (%.1f MB%s) to %d ranks in %.1f ms\n",
                 static_cast<unsigned long long>(scene->version), double(bytes.size()) / 1e6, compress_ ? ", LZ4" : "", mpi_.size(),
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
}

void MpiTransport::broadcast_style(std::shared_ptr<const SceneStyle>& style) {
  std::vector<std::byte> bytes;
  if (is_master()) bytes = serialize(*style);
  const std::span<const std::byte> view = mpi_.broadcast_view(bytes, false, {timeouts_.first_frame, "the style"}, {timeouts_.first_frame, "the rest of the style"});
  if (!is_master()) style = std::make_shared<const SceneStyle>(deserialize_scene_style(view));
}

void MpiTransport::share_scene(std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) {
  broadcast_scene(scene, timeouts_.scene);  // the master may still be tracing, extruding, ...
  broadcast_style(style);
}

void MpiTransport::share_frame(FrameMessage& message, std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) {
  // A renderer waits for the master's next frame while the master draws and writes its own.
  const double wait = frames_ == 0 ? timeouts_.first_frame : 2.0 * timeouts_.frame + 1.0;
  mpi_.broadcast_raw(&message, sizeof message, {wait, "the next frame's state"});
  ++frames_;
  if (message.new_scene) {
    broadcast_scene(scene, timeouts_.first_frame);
    long_barrier_ = true;  // every rank uploads it before the swap
  }
  if (message.new_style) broadcast_style(style);
}

std::function<void()> MpiTransport::before_swap() {
  return [this] {
    mpi_.frame_barrier(frames_, {long_barrier_ ? timeouts_.first_frame : timeouts_.frame, "the frame barrier"});
    long_barrier_ = false;
  };
}

}  // namespace fc
