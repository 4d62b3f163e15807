#include "renderer/gl/headless_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <stdexcept>
#include <vector>

namespace fc {

namespace {

std::string egl_error() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", eglGetError());
  return buf;
}

// A 4.5 core context on `display`, or null.
EGLContext create_core_context(EGLDisplay display) {
  eglBindAPI(EGL_OPENGL_API);
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // No config: EGL_KHR_no_config_context, and rendering goes to framebuffer objects only.
  return eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
}

}  // namespace

GlInfo current_gl_info(std::string platform) {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return {std::move(platform), str(GL_VERSION), str(GL_RENDERER), str(GL_VENDOR)};
}

std::unique_ptr<HeadlessContext> HeadlessContext::create(int device_index) {
  std::unique_ptr<HeadlessContext> c(new HeadlessContext);
  std::string tried;
  auto try_display = [&](EGLDisplay d, const std::string& name) {
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
      tried += (tried.empty() ? "" : "; ") + name + ": eglInitialize failed (" + egl_error() + ")";
      return false;
    }
    EGLContext ctx = create_core_context(d);
    if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
      tried += (tried.empty() ? "" : "; ") + name + ": no OpenGL 4.5 core context (" + egl_error() + ")";
      if (ctx != EGL_NO_CONTEXT) eglDestroyContext(d, ctx);
      return false;
    }
    if (epoxy_gl_version() < 45) {
      tried += (tried.empty() ? "" : "; ") + name + ": OpenGL " + reinterpret_cast<const char*>(glGetString(GL_VERSION));
      eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(d, ctx);
      return false;
    }
    c->display_ = d;
    c->context_ = ctx;
    c->info_ = current_gl_info(name);
    return true;
  };
  if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(std::size_t(count > 0 ? count : 0));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    for (int i = 0; i < count; ++i) {
      if (device_index >= 0 && i != device_index) continue;
      const std::string name = "device " + std::to_string(i);
      // Mesa lists a software device too; it works, but a GPU listed first wins.
      if (try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr), name)) return c;
    }
    if (device_index >= 0 && device_index >= count) {
      tried += (tried.empty() ? "" : "; ") + ("no EGL device " + std::to_string(device_index) + " (" + std::to_string(count) + " found)");
    }
  }
  if (device_index < 0 && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    if (try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless")) return c;
  }
  throw std::runtime_error("no headless OpenGL 4.5 core context: " + (tried.empty() ? std::string("EGL offers no device or surfaceless platform") : tried));
}

HeadlessContext::~HeadlessContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    // No eglTerminate: the display is shared by every context on it in this process.
  }
}

void HeadlessContext::make_current() const {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw std::runtime_error("eglMakeCurrent failed (" + egl_error() + ")");
  }
}

}  // namespace fc
