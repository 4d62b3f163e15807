// Whether a triangle's plane (triangle_planes.comp: its unit normal as wound, n . p = w) faces
// the eye: exact mode's one rule for the side of a fragment (exact_fragment.glsl) and for the
// back faces a view leaves out (front_faces.comp). Needs u_eye, u_view_dir, u_orthographic.
bool plane_faces_eye(vec4 p) { return u_orthographic ? dot(p.xyz, u_view_dir) <= 0.0 : dot(p.xyz, u_eye) >= p.w; }
