#version 450 core
// The implicit flow volume ray-marched (implicit-flow-volumes paper §5; the modern form of its
// view-aligned slices): per pixel the ray through the volume's box, ended at the opaque depth,
// sampled at multiples of the step from the eye (the eye plane for orthographic views), so the
// tiles of a wall sample the same points as one big frustum. Per sample the (f, u, v) lookup,
// then the inflow texture of surface f at (u, v) for colour and opacity (the dependent lookup),
// the opacity for the step's length; composited front to back, written premultiplied.
uniform mat4 u_inverse_view_projection;
uniform vec4 u_pixel_to_ndc;  // target pixel -> NDC: (pixel + 0.5) * xy + zw
uniform vec3 u_eye;
uniform bool u_orthographic;
uniform sampler2D u_opaque_depth;
uniform usampler3D u_surface;  // f, 255 where no surface
uniform sampler3D u_uv;
uniform sampler2DArray u_inflow;
uniform usampler1D u_layer_of_surface;  // 0: none, else layer + 1
uniform vec3 u_box_lo, u_box_hi;
uniform vec3 u_dims;
uniform float u_step;
uniform float u_density;

layout(location = 0) out vec4 out_color;

void main() {
  vec2 ndc = gl_FragCoord.xy * u_pixel_to_ndc.xy + u_pixel_to_ndc.zw;
  vec4 n = u_inverse_view_projection * vec4(ndc, -1.0, 1.0), f = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
  vec3 near = n.xyz / n.w, far = f.xyz / f.w;
  vec3 o = u_orthographic ? near : u_eye;
  vec3 d = normalize(far - near);
  // The ray's stretch inside the box.
  vec3 inv = 1.0 / d;
  vec3 a = (u_box_lo - o) * inv, b = (u_box_hi - o) * inv;
  vec3 lo = min(a, b), hi = max(a, b);
  float t0 = max(max(lo.x, lo.y), max(lo.z, 0.0)), t1 = min(min(hi.x, hi.y), hi.z);
  float depth = texelFetch(u_opaque_depth, ivec2(gl_FragCoord.xy), 0).r;
  if (depth < 1.0) {
    vec4 p = u_inverse_view_projection * vec4(ndc, 2.0 * depth - 1.0, 1.0);
    t1 = min(t1, dot(p.xyz / p.w - o, d));
  }
  if (!(t1 > t0)) discard;
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  vec3 extent = u_box_hi - u_box_lo;
  float k0 = ceil(t0 / u_step), k1 = floor(t1 / u_step);
  for (float k = k0; k <= k1 && k - k0 < 4096.0; k += 1.0) {
    vec3 p = o + (k * u_step) * d;
    vec3 tc = ((p - u_box_lo) / extent * (u_dims - 1.0) + 0.5) / u_dims;  // texel centres at the samples
    uint surface = texture(u_surface, tc).r;
    if (surface == 255u) continue;
    uint layer = texelFetch(u_layer_of_surface, int(surface), 0).r;
    if (layer == 0u) continue;
    vec4 paint = texture(u_inflow, vec3(texture(u_uv, tc).rg, float(layer - 1u)));
    float a_s = 1.0 - exp(-u_density * paint.a * u_step);
    color += (1.0 - alpha) * a_s * paint.rgb;
    alpha += (1.0 - alpha) * a_s;
    if (alpha > 0.995) break;
  }
  if (alpha <= 0.0) discard;
  out_color = vec4(color, alpha);
}
