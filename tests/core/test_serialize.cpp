#include <gtest/gtest.h>

#include "core/serialize.h"
#include "master/fields/analytic_fields.h"

namespace fc {
namespace {

LineSet sample_lines() {
  LineSet s;
  const glm::vec3 a[] = {{0, 0, 0}, {1, 0, 0}, {2, 0.5f, 0}};
  append_line(s, a, 3);
  append_line(s, a, 2);
  s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 0, 0}};
  s.set_vertex_attribute("speed", {1, 2, 3, 4, 5});
  s.set_line_attribute("length", {2.1f, 1});
  return s;
}

void expect_error(const std::vector<std::byte>& bytes, const std::string& fragment) {
  try {
    deserialize_line_set(bytes);
    FAIL() << "accepted bytes that should fail with '" << fragment << "'";
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Serialize, LineSetRoundTrips) {
  const LineSet s = sample_lines();
  EXPECT_EQ(deserialize_line_set(serialize(s)), s);
}

TEST(Serialize, VectorFieldRoundTrips) {
  const VectorField f = abc_field({5, 4, 3});
  EXPECT_EQ(deserialize_vector_field(serialize(f)), f);
}

TEST(Serialize, CorruptionTruncationAndWrongTypeAreErrors) {
  const std::vector<std::byte> good = serialize(sample_lines());
  std::vector<std::byte> b = good;
  b[good.size() / 2] ^= std::byte{0x40};
  expect_error(b, "checksum mismatch");
  b = good;
  b.resize(good.size() - 3);
  expect_error(b, "truncated");
  b = good;
  b[4] = std::byte{kSerializationVersion + 1};  // version
  expect_error(b, "format version " + std::to_string(kSerializationVersion + 1));
  expect_error(serialize(abc_field({2, 2, 2})), "wrong magic");
  expect_error({}, "shorter than the header");
}

TEST(Serialize, ChecksumDependsOnEveryByte) {
  std::vector<std::byte> a(37, std::byte{1});
  const auto h = checksum64(a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = std::byte{2};
    EXPECT_NE(checksum64(a), h) << "byte " << i;
    a[i] = std::byte{1};
  }
}

}  // namespace
}  // namespace fc

#include "gpu/attributes/curve_attributes.h"
#include "gpu/distance/traveled_distance.h"
#include "gpu/extrude/extrude.h"

namespace fc {
namespace {

// Two surfaces (opaque and volumetric with its table), a constant colour, lights.
Scene sample_scene() {
  const Backend backend = Backend::cpu(1);
  LineSet lines;
  const glm::vec3 a[] = {{0, 0, 0}, {0.5f, 0.1f, 0}, {1, 0, 0.2f}}, b[] = {{0, 1, 0}, {0.3f, 1.2f, 0.1f}};
  append_line(lines, a, 3);
  append_line(lines, b, 2);
  compute_curve_attributes(lines, backend);
  ExtrudeParams p;
  p.glyph_attribute = "t";
  p.color_attribute = "curvature";
  p.radius = 0.05f;
  Scene s;
  s.version = 42;
  Material focus;
  focus.color = glm::vec3(1.f, 0.5f, 0.f);
  s.surfaces.push_back(Surface{extrude_lines(lines, p, backend), {}, focus});
  Material context;
  context.transparent = true;
  context.sigma = 30.f;
  context.opacity_map = {0.2f, 1.f};
  context.ao_opacity_map = {1.f, 0.3f, 0.1f};
  context.colormap = "magma";
  context.value_window = {0.1f, 0.8f};
  context.opacity_window = {-0.5f, 0.5f};
  s.surfaces.push_back(Surface{extrude_lines(lines, p, backend), build_distance_table(make_circle(16), 32, backend), context});
  LineSurface drawn;
  drawn.lines.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  drawn.lines.offsets = {0, 3};
  drawn.lines.color_value = {0.f, 0.5f, 1.f};
  drawn.lines.opacity_value = {1.f, 0.25f, 0.f};
  drawn.lines.arc_length = {0.f, 1.f, 2.f};
  drawn.lines.occlusion = {{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, {}, {1, 1, 1, 1, 1, 1}};
  drawn.material = context;
  drawn.style.halo = HaloMode::Colored;
  drawn.style.halo_color = {0.1f, 0.2f, 0.3f};
  drawn.style.world_width = true;
  drawn.style.width = 0.01f;
  drawn.style.shading.shininess = 12.f;
  s.lines.push_back(drawn);
  s.lighting.headlight = false;
  s.lighting.lights.push_back(PointLight{{1, 2, 3}, {1, 0.9f, 0.8f}, 5.f});
  s.color_range = {"curvature", 0.f, 12.f, 0.5f, 7.f};
  s.opacity_range = {"t", 0.f, 1.f, 0.01f, 0.99f};
  return s;
}

TEST(Serialize, SceneRoundTripsAndRejectsDamage) {
  const Scene s = sample_scene();
  const std::vector<std::byte> bytes = serialize(s);
  EXPECT_EQ(deserialize_scene(bytes), s);
  std::vector<std::byte> flipped = bytes;
  flipped[flipped.size() / 2] ^= std::byte{0x10};
  EXPECT_THROW(deserialize_scene(flipped), SerializationError);
  EXPECT_THROW(deserialize_scene(std::span(bytes).first(bytes.size() - 3)), SerializationError);
  EXPECT_THROW(deserialize_scene(serialize(LineSet{})), SerializationError);  // another kind of image
  // Contents that pass the checksum but not validation: an index past the vertices.
  Scene bad = s;
  bad.surfaces[0].mesh.indices[0] = 1u << 30;
  try {
    deserialize_scene(serialize(bad));
    FAIL();
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find("surface 0"), std::string::npos) << e.what();
  }
  // Closed meshes and their chunks travel; a chunk whose box leaves out a vertex is refused.
  ASSERT_TRUE(s.surfaces[0].mesh.closed);
  ASSERT_FALSE(s.surfaces[0].mesh.chunks.empty());
  Scene open = s;
  open.surfaces[0].mesh.closed = false;
  EXPECT_EQ(deserialize_scene(serialize(open)).surfaces[0].mesh.closed, false);
  Scene bad_box = s;
  bad_box.surfaces[1].mesh.chunks[0].hi.x -= 0.01f;
  try {
    deserialize_scene(serialize(bad_box));
    FAIL();
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find("surface 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("chunk 0's box leaves out vertex"), std::string::npos) << e.what();
  }
  // The value ranges travel; a window that does not rise, or a range out of order, is refused.
  EXPECT_EQ(deserialize_scene(bytes).color_range.robust_hi, 7.f);
  EXPECT_EQ(deserialize_scene(bytes).surfaces[1].material.value_window, glm::vec2(0.1f, 0.8f));
  Scene flat = s;
  flat.surfaces[1].material.value_window = {0.5f, 0.5f};
  EXPECT_THROW(deserialize_scene(serialize(flat)), SerializationError);
  Scene upside_down = s;
  upside_down.color_range.robust_lo = 9.f;
  EXPECT_THROW(deserialize_scene(serialize(upside_down)), SerializationError);
  Scene flow = s;  // the last surface an implicit flow's
  flow.flow_surfaces = 1;
  EXPECT_EQ(deserialize_scene(serialize(flow)).flow_surfaces, 1u);
  flow.flow_surfaces = std::uint32_t(s.surfaces.size() + 1);
  EXPECT_THROW(deserialize_scene(serialize(flow)), SerializationError);
  Scene volume = s;  // an implicit flow volume and its paint travel with the scene
  ImplicitVolume iv;
  iv.dims = {2, 2, 3};
  iv.surface.assign(12, 1);
  iv.flag.assign(12, 0);
  iv.flag[5] = 2;
  iv.u.assign(12, 100);
  iv.v.assign(12, 65535);
  iv.time.assign(12, 0.5f);
  iv.mean_of = "vorticity_magnitude";
  iv.mean.assign(12, 2.f);
  volume.implicit = iv;
  volume.inflow.push_back({1, inflow_pattern("checker", 4, 2, glm::vec4(1.f), 2)});
  volume.volume_look.density = 3.f;
  volume.volume_look.table = {opacity_table("puffs", 16), 0.25f, -2.f};
  volume.volume_look.age_from = 0.5f, volume.volume_look.age_to = 4.f;
  volume.volume_look.detail = detail_pattern("dots", 16, glm::vec4(0.f, 0.f, 1.f, 1.f), 4);
  volume.volume_look.detail_tiles = {2.f, 3.f};
  volume.volume_look.detail_mode = DetailMode::Over;
  volume.volume_look.detail_table = {opacity_table("bands", 8), 2.f, 1.f};
  EXPECT_EQ(deserialize_scene(serialize(volume)), volume);
  Scene bad_age = volume;  // a release that starts but never ends
  bad_age.volume_look.age_to = -1.f;
  EXPECT_THROW(deserialize_scene(serialize(bad_age)), SerializationError);
  Scene unnamed_mean = volume;  // a mean must say of what
  unnamed_mean.implicit->mean_of.clear();
  EXPECT_THROW(deserialize_scene(serialize(unnamed_mean)), SerializationError);
  volume.implicit->mean.pop_back();
  EXPECT_THROW(deserialize_scene(serialize(volume)), SerializationError);
  volume.implicit->mean.push_back(2.f);
  volume.implicit->time.pop_back();
  EXPECT_THROW(deserialize_scene(serialize(volume)), SerializationError);
  Scene short_lines = s;
  short_lines.lines[0].lines.arc_length.pop_back();
  try {
    deserialize_scene(serialize(short_lines));
    FAIL();
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find("arc_length has 2 values for 3 vertices"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// A style carries the legend, its corner and the materials' value windows; a corner no build
// knows (a garbled packet) is refused.
TEST(Serialize, AStyleCarriesTheLegendAndTheValueWindows) {
  SceneStyle s;
  s.version = 3;
  s.view.legend = true;
  s.view.legend_corner = RenderStyle::Corner::TopLeft;
  Material m;
  m.value_window = {0.25f, 0.5f};
  s.surfaces.push_back(m);
  const SceneStyle back = deserialize_scene_style(serialize(s));
  EXPECT_EQ(back, s);
  SceneStyle bad = s;
  bad.view.legend_corner = RenderStyle::Corner(7);
  EXPECT_THROW(deserialize_scene_style(serialize(bad)), SerializationError);
}

}  // namespace
}  // namespace fc
