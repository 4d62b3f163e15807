#pragma once
// What every OpenGL context provider offers: the headless one (EGL) and windows (GLFW).
#include <string>

namespace fc {

struct GlInfo {
  std::string platform;  // "device N", "surfaceless" or "window"
  std::string version, renderer, vendor;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() const = 0;
  virtual const GlInfo& info() const = 0;
};

// Fills version, renderer and vendor from the current context.
GlInfo current_gl_info(std::string platform);

}  // namespace fc
