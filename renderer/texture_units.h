#pragma once
// The texture units, named in one place. Within one program every sampler has a unit of its
// own; programs that never draw together (the console, the simulator's outside view) reuse
// unit 0. GL 4.5 guarantees 16 units per fragment stage: 0-15.
#include <epoxy/gl.h>

namespace fc::unit {

inline constexpr GLuint kTransfer = 0;       // a material's colour over the value
inline constexpr GLuint kDistance = 1;       // a surface's distance table (volumetric opacity)
inline constexpr GLuint kLayerOfValue = 2;   // its layer per glyph value
inline constexpr GLuint kMomentB0 = 3;       // MBOIT: the zeroth moment
inline constexpr GLuint kMoments = 4;        // MBOIT: moments 1-4
inline constexpr GLuint kAccumulated = 5;    // MBOIT: the transparent colour accumulated
inline constexpr GLuint kNormals = 7;        // outlines: normals and eye distances
inline constexpr GLuint kPreviousDepth = 8;  // depth peeling: the last layer's depth
inline constexpr GLuint kCopySource = 9;     // full-screen copies
inline constexpr GLuint kOpacityMap = 10;    // a material's opacity over the value
inline constexpr GLuint kMomentsExtra = 11;  // MBOIT: moments 5-8
inline constexpr GLuint kOpaqueDepth = 12;   // depth peeling: the opaque depth
inline constexpr GLuint kAoOpacityMap = 13;  // a material's opacity over the line AO
inline constexpr GLuint kLineShading = 14;   // illuminated lines' shading texture
inline constexpr GLuint kStripes = 15;       // a flow surface's streamline stripes (shaders/stripes.glsl)
// The implicit flow volume's programs (renderer/volume_pass.cpp), beside kOpaqueDepth, the MBOIT
// moments (kMomentB0, kMoments, kMomentsExtra) and depth peeling's kPreviousDepth.
inline constexpr GLuint kVolumeSurface = 1;  // f and the mixed flag per sample
inline constexpr GLuint kVolumeUv = 2;       // (u, v) per sample
inline constexpr GLuint kVolumeTime = 6;     // t per sample
inline constexpr GLuint kInflow = 7;         // the inflow textures, one layer per surface
inline constexpr GLuint kVolumeTables = 13;  // the opacity tables over t
inline constexpr GLuint kVolumeDetail = 14;  // the dual (detail) texture
inline constexpr GLuint kLayerDepth = 15;    // depth peeling: the layer just peeled
inline constexpr GLuint kGuiFont = 0;        // the console's font (its own program)
inline constexpr GLuint kLegendFont = 1;     // the colour legend's glyphs (its own program, beside kTransfer)
inline constexpr GLuint kGuiPanel = 0;       // the console's panel in the room (its own program)
inline constexpr GLuint kChannelImage = 0;   // the simulator's channel images (its own program)

}  // namespace fc::unit
