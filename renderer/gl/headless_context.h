#pragma once
// An OpenGL 4.5 core context without a window, through EGL: the device platform
// (EGL_EXT_platform_device, the GPU picked by index) where present, else Mesa's surfaceless
// platform (llvmpipe on machines without a GPU). The default EGL display with a pbuffer is not
// used: it fails when no X server runs.
#include <memory>
#include <string>

#include "renderer/gl/gl_context.h"

namespace fc {

class HeadlessContext : public GlContext {
 public:
  // device_index < 0: the first device that gives a 4.5 core context. Throws std::runtime_error
  // saying what EGL or GL offered when no 4.5 core context can be made.
  static std::unique_ptr<HeadlessContext> create(int device_index = -1);
  ~HeadlessContext() override;
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void make_current() const override;
  const GlInfo& info() const override { return info_; }

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  GlInfo info_;
};

}  // namespace fc
