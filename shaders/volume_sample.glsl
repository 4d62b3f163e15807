// The implicit flow volume's samples (implicit-flow-volumes paper §5), shared by the passes that
// march it (shaders/volume*.frag). A pixel's ray is sampled at multiples of the step from the eye
// (from the eye plane for orthographic views), offset by a share of a step that is a function
// of the pixel's place in the whole image (interleaved gradient noise): hard paint edges show as
// fine noise instead of rings of equal sample count, and the tiles of a wall still sample the
// same points as one big frustum. Per sample the (f, u, v, t) lookup, then the inflow texture of surface f at
// (u, v) for colour and opacity (the dependent lookup), modulated by the opacity table over t
// shifted with the phase (§5.2), cut at the release age, and combined with the tileable detail
// texture (§5.3). Needs the frame uniforms (renderer/pass_state.cpp).
uniform mat4 u_inverse_view_projection;
uniform vec3 u_eye;
uniform vec3 u_view_dir;
uniform bool u_orthographic;
uniform vec2 u_viewport_size;  // of the whole image, its guard band and clip margin included
uniform vec2 u_pixel_origin;   // where this target's pixel (0, 0) lies in it (whole pixels)
uniform usampler3D u_surface_layer;  // the inflow layer + 1 of f (0: none), and whether a neighbour has another f
uniform sampler3D u_uv;
uniform sampler3D u_time;
uniform sampler2DArray u_inflow;
uniform sampler1DArray u_tables;        // opacity over t: layer 0 the paint's, 1 the detail's
uniform sampler2D u_detail;
uniform vec3 u_box_lo, u_box_hi;
uniform vec3 u_dims;
uniform float u_step;
uniform float u_density;
uniform vec4 u_table_shift;  // per table (paint xy, detail zw): 1 / period, and the shift cycles x phase
uniform float u_age;         // the release age; negative: none
uniform vec2 u_detail_tiles;
// Compiled in (renderer/volume_pass.cpp): DETAIL_MODE 0 no detail, 1 the detail replaces the
// paint's colour, 2 it goes over the paint; TIMED 1 where the advection time is read (a table,
// a release age).
struct VolumeRay {
  vec3 o, d;
  float t0, t1;           // the stretch inside the box
  float width, spread;    // a pixel's world size at distance t: width + spread t
  float offset;           // the samples lie at (k + offset) x step
};

// From the pixel's place in the whole image (whole numbers + 0.5: exact), so that a tile's rays
// are bit for bit the whole image's (shaders/exact_fragment.glsl does the same).
vec2 pixel_ndc(vec2 frag) { return (frag + u_pixel_origin) * (2.0 / u_viewport_size) - 1.0; }

vec3 unproject(vec2 ndc, float z) {
  vec4 p = u_inverse_view_projection * vec4(ndc, z, 1.0);
  return p.xyz / p.w;
}

VolumeRay volume_ray(vec2 frag) {
  VolumeRay r;
  vec2 ndc = pixel_ndc(frag);
  vec3 near = unproject(ndc, -1.0), far = unproject(ndc, 1.0);
  r.o = u_orthographic ? near : u_eye;
  r.d = normalize(far - near);
  vec3 beside = unproject(pixel_ndc(frag + vec2(1.0, 0.0)), -1.0);
  r.width = u_orthographic ? length(beside - near) : 0.0;
  r.spread = u_orthographic ? 0.0 : length(normalize(beside - u_eye) - r.d);
  vec3 inv = 1.0 / r.d;
  vec3 a = (u_box_lo - r.o) * inv, b = (u_box_hi - r.o) * inv;
  vec3 lo = min(a, b), hi = max(a, b);
  r.t0 = max(max(lo.x, lo.y), max(lo.z, 0.0));
  r.t1 = min(min(hi.x, hi.y), hi.z);
  vec2 pixel = floor(frag + u_pixel_origin);
  r.offset = fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
  return r;
}

// The distance along the ray of a depth-buffer value at this pixel.
float ray_distance(VolumeRay r, vec2 frag, float depth) {
  return dot(unproject(pixel_ndc(frag), 2.0 * depth - 1.0) - r.o, r.d);
}

// The samples (k + offset) x step in (ta, tb]: the first and last k.
vec2 sample_range(VolumeRay r, float ta, float tb) { return vec2(floor(ta / u_step - r.offset) + 1.0, floor(tb / u_step - r.offset)); }
float sample_distance(VolumeRay r, float k) { return (k + r.offset) * u_step; }

float step_alpha(float a) { return 1.0 - exp(-u_density * a * u_step); }

// The distance the moments' depth is measured in (shaders/volumetric.glsl moment_distance).
float eye_distance(vec3 p) { return u_orthographic ? dot(p - u_eye, u_view_dir) : length(p - u_eye); }

uniform vec3 u_tc_scale, u_tc_offset;  // world -> texture coordinate, texel centres at the samples
vec3 texture_coordinate(vec3 p) { return p * u_tc_scale + u_tc_offset; }

// The paint at p, straight (not premultiplied); alpha 0 where there is none. `footprint` is the
// world size of the pixel there: the detail texture's level of detail follows it.
vec4 volume_paint(VolumeRay r, vec3 p, float footprint) {
  vec3 tc = texture_coordinate(p);
  uvec2 f = textureLod(u_surface_layer, tc, 0.0).rg;  // nearest: the sample whose texel holds p
  int layer = int(f.r);
  if (layer == 0) return vec4(0.0);
  // Where the samples about it came from different surfaces, filtering would mix their
  // parameterizations: the nearest sample's (u, v) and t instead, filtered at its texel's
  // centre, so that either way it is one lookup and no branch (a CPU rasterizer runs both
  // sides of one).
  // (Inside the box tc x dims is in [0.5, dims - 0.5]: its floor is that sample's index, and
  // 1 / u_dims is hoisted out of the march, a division per sample is not.)
  vec3 at = f.g != 0u ? (floor(tc * u_dims) + 0.5) * (1.0 / u_dims) : tc;
  vec2 uv = textureLod(u_uv, at, 0.0).rg;
  vec4 paint = textureLod(u_inflow, vec3(uv, float(layer - 1)), 0.0);
#if DETAIL_MODE != 2
  if (paint.a <= 0.0) return vec4(0.0);
#endif
  float t = 0.0;
#if TIMED
  t = textureLod(u_time, at, 0.0).r;
  if (u_age >= 0.0 && t > u_age) return vec4(0.0);
  paint.a *= textureLod(u_tables, vec2(t * u_table_shift.x - u_table_shift.y, 0.0), 0.0).r;
#endif
#if DETAIL_MODE != 0
  {
    // The detail's gradients across the pixel: (u, v) a footprint away, across the ray.
    vec3 e1 = normalize(cross(r.d, abs(r.d.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 e2 = cross(r.d, e1);
    vec2 dx = (textureLod(u_uv, texture_coordinate(p + footprint * e1), 0.0).rg - uv) * u_detail_tiles;
    vec2 dy = (textureLod(u_uv, texture_coordinate(p + footprint * e2), 0.0).rg - uv) * u_detail_tiles;
    vec4 d = textureGrad(u_detail, uv * u_detail_tiles, dx, dy);
    d.a *= textureLod(u_tables, vec2(t * u_table_shift.z - u_table_shift.w, 1.0), 0.0).r;
#if DETAIL_MODE == 1
    paint.rgb = mix(paint.rgb, d.rgb, d.a);
#else
    float a = d.a + paint.a * (1.0 - d.a);
    paint.rgb = a > 0.0 ? (d.rgb * d.a + paint.rgb * paint.a * (1.0 - d.a)) / a : vec3(0.0);
    paint.a = a;
#endif
  }
#endif
  return paint;
}
