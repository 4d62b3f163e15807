#pragma once
// The offscreen images one frame is rendered into, sized to the view plus its guard band:
// colour, viewer-facing normals and depth of the opaque pass (the outline pass reads the
// last two), and, made on first use, the moment and accumulation targets of MBOIT and the
// layer targets of depth peeling. The transparent passes depth-test against the opaque depth.
#include "renderer/gl/gl_object.h"

namespace fc {

struct FrameTargets {
  int width = 0, height = 0;
  GlTexture color, normal, depth;
  GlFramebuffer fbo;  // color + normal + depth
  GlFramebuffer color_fbo;  // color alone: passes that read the depth while drawing (the volume)
  // MBOIT: b0 (R32F), moments 1-4 and 5-8 (RGBA32F), the weighted colour sum (RGBA32F).
  GlTexture b0, b, b_extra, accum;
  GlFramebuffer moment_fbo, accum_fbo;  // both depth-test against `depth`
  // The same without the depth: for the volume's full-screen passes, which read it.
  GlFramebuffer moment_color_fbo, accum_color_fbo;
  // Depth peeling: the current layer and two alternating layer depths.
  GlTexture peel_color, peel_depth[2];
  GlFramebuffer peel_fbo;

  // (Re)allocates for a new size; a no-op when it is unchanged.
  void resize(int width, int height);
  void ensure_mboit();
  void ensure_peeling();

 private:
  void ensure_accumulation();
};

}  // namespace fc
