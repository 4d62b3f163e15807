// Where a mesh vertex lies this frame: a width pulse scales the cross-section about its ring's
// centre (the dash keeps a thin tube rather than none). One rule for mesh.vert, the exact
// mode's triangle planes and corners (triangle_planes.comp, volumetric.glsl). Needs the Rings
// buffer (`ring`, five vec4s per ring: mesh.vert) and pulse.glsl.
vec3 placed(vec3 position, uint ring_id) {
  vec4 centre = ring[5u * ring_id];
  float width = pulse_width() ? max(pulse_factor(ring[5u * ring_id + 3u].y), 0.15) : 1.0;
  return centre.xyz + (position - centre.xyz) * width;
}
