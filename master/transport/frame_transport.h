#pragma once
// Two transports, one interface (DESIGN.md): how the master's scene and per-frame state reach
// the renderers. Local: the renderer threads are in this process and share the Scene by
// pointer, nothing is copied. MPI: rank 0 serializes a new scene version once and broadcasts
// it, then the frame state every frame; every rank swaps after one barrier.
#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

#include "core/frame_state.h"
#include "core/scene.h"
#include "core/scene_style.h"

namespace fc {

class MpiSession;

// What the master sends before every frame.
struct FrameMessage {
  FrameState state;
  std::uint32_t stop = 0;       // 1: no more frames
  std::uint32_t new_scene = 0;  // 1: `scene` is a new version, the one this frame draws
  std::uint32_t new_style = 0;  // 1: `style` is a new version (materials, render style), applied from this frame
};
static_assert(std::is_trivially_copyable_v<FrameMessage>);

class FrameTransport {
 public:
  virtual ~FrameTransport() = default;
  virtual bool is_master() const = 0;
  // The master's scene and style reach every renderer (the master's arguments are read, the
  // others' filled in).
  virtual void share_scene(std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) = 0;
  // The master's message (and with new_scene its new scene, with new_style its new style)
  // reach every renderer, before the frame that uses them.
  virtual void share_frame(FrameMessage& message, std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) = 0;
  // Runs after this process's windows have drawn and before they swap.
  virtual std::function<void()> before_swap() = 0;
};

// Renderer threads in this process: nothing to send.
class LocalTransport final : public FrameTransport {
 public:
  bool is_master() const override { return true; }
  void share_scene(std::shared_ptr<const Scene>&, std::shared_ptr<const SceneStyle>&) override {}
  void share_frame(FrameMessage&, std::shared_ptr<const Scene>&, std::shared_ptr<const SceneStyle>&) override {}
  std::function<void()> before_swap() override { return {}; }
};

// How long ranks wait for each other before a hung one ends the job (config/display.h).
struct MpiTimeouts {
  double frame = 10.0;          // a frame's barrier
  double first_frame = 120.0;   // the first frame's, and those of frames with a new scene
  double scene = 3600.0;        // the master building the scene it starts with
};

// Ranks of an MPI job; `compress` LZ4-compresses scene broadcasts.
class MpiTransport final : public FrameTransport {
 public:
  MpiTransport(const MpiSession& mpi, bool compress, MpiTimeouts timeouts = {}) : mpi_(mpi), compress_(compress), timeouts_(timeouts) {}
  bool is_master() const override;
  void share_scene(std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) override;
  void share_frame(FrameMessage& message, std::shared_ptr<const Scene>& scene, std::shared_ptr<const SceneStyle>& style) override;
  std::function<void()> before_swap() override;

 private:
  void broadcast_scene(std::shared_ptr<const Scene>& scene, double first_wait);
  void broadcast_style(std::shared_ptr<const SceneStyle>& style);
  const MpiSession& mpi_;
  bool compress_;
  MpiTimeouts timeouts_;
  std::uint64_t frames_ = 0;    // frames shared so far
  bool long_barrier_ = true;    // the next barrier waits first_frame (first frame, new scene)
};

}  // namespace fc
