// Shared by the mesh fragment shaders: GGX microfacet specular with a Lambert base (the
// paper's [Wol18] model), lit by a headlight at the eye and point lights. Included with
// #include "shading.glsl".
const float PI = 3.14159265358979;

float ggx_distribution(float n_dot_h, float alpha) {
  float a2 = alpha * alpha;
  float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

float smith_g1(float n_dot_x, float alpha) {
  float k = alpha * 0.5;
  return n_dot_x / (n_dot_x * (1.0 - k) + k);
}

// GGX with a Lambert base for one light from direction l (unit) at normal n seen along v.
vec3 ggx_light(vec3 n, vec3 v, vec3 l, vec3 base, float roughness) {
  vec3 h = normalize(l + v);
  float n_dot_l = max(dot(n, l), 0.0), n_dot_v = max(dot(n, v), 1e-4), n_dot_h = max(dot(n, h), 0.0);
  float alpha = roughness * roughness;
  vec3 f0 = vec3(0.04);
  // pow() is undefined below 0, and dot(h, v) can round above 1: clamp first.
  vec3 fresnel = f0 + (1.0 - f0) * pow(clamp(1.0 - dot(h, v), 0.0, 1.0), 5.0);
  float spec = ggx_distribution(n_dot_h, alpha) * smith_g1(n_dot_l, alpha) * smith_g1(n_dot_v, alpha) / (4.0 * n_dot_v + 1e-4);
  return (1.0 - fresnel) * base * n_dot_l + fresnel * spec * n_dot_l;
}

// The scene's lighting (core/scene.h Lighting): the headlight at the eye, point lights with
// intensity over squared distance, and a little ambient. Whether the headlight is on and how
// many point lights there are is compiled in (FC_HEADLIGHT, FC_POINT_LIGHTS: the frame's
// features), since llvmpipe runs an if's body and one trip of a loop whatever a uniform says.
#if !defined(FC_HEADLIGHT) || !defined(FC_POINT_LIGHTS)
#error "compiled without the frame's features (FC_HEADLIGHT, FC_POINT_LIGHTS)"
#endif
#if FC_POINT_LIGHTS > 0
uniform vec3 u_light_position[FC_POINT_LIGHTS];
uniform vec3 u_light_radiance[FC_POINT_LIGHTS];  // colour x intensity
#endif

// Features the renderer compiles in only when a frame uses them (FC_AO, FC_CUTOFF; FC_PULSE in
// pulse.glsl): on llvmpipe every varying and instruction costs every triangle and fragment.
#ifndef FC_AO
#define FC_AO 0
#endif
#ifndef FC_CUTOFF
#define FC_CUTOFF 0
#endif

// The distance from the eye (for orthographic views, along the viewing direction): what the
// outline pass compares between neighbours. From the interpolated world position, in full
// float precision (depth-buffer values reconstructed through the projection are coarser).
float eye_distance(vec3 world, vec3 eye, vec3 view_dir, bool orthographic) {
  return orthographic ? dot(world - eye, view_dir) : length(world - eye);
}

// The depth cut-off: true for a fragment at `world` nearer than u_depth_cutoff to the camera
// plane through `eye` facing `view_dir`.
#if FC_CUTOFF
uniform float u_depth_cutoff;
bool cut_off(vec3 world, vec3 eye, vec3 view_dir) { return u_depth_cutoff > 0.0 && dot(world - eye, view_dir) < u_depth_cutoff; }
#else
bool cut_off(vec3 world, vec3 eye, vec3 view_dir) { return false; }
#endif

// The colour transfer function's input: the value, or with FC_DEPTH_COLOR the distance from
// the eye as a share of the scene's range of distances (near 0, far 1), per frame.
#ifndef FC_DEPTH_COLOR
#define FC_DEPTH_COLOR 0
#endif
#if FC_DEPTH_COLOR
uniform vec2 u_color_depth_range;
float color_input(float value, vec3 world, vec3 eye, vec3 view_dir, bool orthographic) {
  float d = orthographic ? dot(world - eye, view_dir) : length(world - eye);
  return clamp((d - u_color_depth_range.x) / max(u_color_depth_range.y - u_color_depth_range.x, 1e-6), 0.0, 1.0);
}
#else
float color_input(float value, vec3 world, vec3 eye, vec3 view_dir, bool orthographic) { return clamp(value, 0.0, 1.0); }
#endif

// Line AO darkens the light a surface receives by this share of its occlusion.
#if FC_AO
uniform float u_ao_strength;
vec3 occluded(vec3 color, float occlusion) { return color * (1.0 - u_ao_strength * clamp(occlusion, 0.0, 1.0)); }
#else
vec3 occluded(vec3 color, float occlusion) { return color; }
#endif

vec3 shade_surface(vec3 n, vec3 v, vec3 world, vec3 base, float roughness) {
  vec3 c = 0.08 * base;
#if FC_HEADLIGHT
  c += ggx_light(n, v, v, base, roughness);
#endif
#if FC_POINT_LIGHTS > 0
  for (int i = 0; i < FC_POINT_LIGHTS; ++i) {
    vec3 to_light = u_light_position[i] - world;
    float d2 = max(dot(to_light, to_light), 1e-8);
    c += ggx_light(n, v, to_light * inversesqrt(d2), base, roughness) * u_light_radiance[i] / d2;
  }
#endif
  return c;
}
