#include "core/serialize.h"

#include <string>

namespace fc {
namespace {

constexpr char kFieldMagic[4] = {'F', 'C', 'V', 'F'};
constexpr char kLinesMagic[4] = {'F', 'C', 'L', 'S'};
constexpr char kSceneMagic[4] = {'F', 'C', 'S', 'C'};
constexpr char kStyleMagic[4] = {'F', 'C', 'S', 'T'};
constexpr std::size_t kHeaderSize = 4 + 4 + 8 + 8;

std::vector<std::byte> frame(const char (&magic)[4], std::vector<std::byte> payload) {
  ByteWriter w;
  w.buffer().reserve(kHeaderSize + payload.size());
  w.bytes(magic, 4);
  w.u32(kSerializationVersion);
  w.u64(payload.size());
  w.u64(checksum64(payload));
  w.bytes(payload.data(), payload.size());
  return std::move(w.buffer());
}

// Checks the header and returns the payload.
std::span<const std::byte> unframe(const char (&magic)[4], std::span<const std::byte> b,
                                   const char* what) {
  if (b.size() < kHeaderSize) {
    throw SerializationError(std::string(what) + ": " + std::to_string(b.size()) +
                             " bytes is shorter than the header");
  }
  ByteReader r(b);
  char m[4];
  r.bytes(m, 4, "magic");
  if (std::memcmp(m, magic, 4) != 0) {
    throw SerializationError(std::string(what) + ": wrong magic (not a " + what + " image)");
  }
  const std::uint32_t version = r.u32("version");
  if (version != kSerializationVersion) {
    throw SerializationError(std::string(what) + ": format version " + std::to_string(version) +
                             ", this build reads version " +
                             std::to_string(kSerializationVersion));
  }
  const std::uint64_t size = r.u64("payload size");
  const std::uint64_t sum = r.u64("checksum");
  if (size != b.size() - kHeaderSize) {
    throw SerializationError(std::string(what) + ": header says " + std::to_string(size) +
                             " payload bytes, got " + std::to_string(b.size() - kHeaderSize) +
                             " (truncated or padded)");
  }
  auto payload = b.subspan(kHeaderSize);
  if (checksum64(payload) != sum) {
    throw SerializationError(std::string(what) + ": checksum mismatch (data is corrupted)");
  }
  return payload;
}

void write_attributes(ByteWriter& w, const std::vector<Attribute>& list) {
  w.u32(std::uint32_t(list.size()));
  for (const Attribute& a : list) {
    w.string(a.name);
    w.f32(a.min);
    w.f32(a.max);
    w.array(a.values);
  }
}

std::vector<Attribute> read_attributes(ByteReader& r) {
  const std::uint32_t n = r.u32("attribute count");
  if (n > r.remaining()) throw SerializationError("attribute count " + std::to_string(n) + " is absurd");
  std::vector<Attribute> list(n);
  for (Attribute& a : list) {
    a.name = r.string("attribute name");
    a.min = r.f32("attribute min");
    a.max = r.f32("attribute max");
    a.values = r.array<float>("attribute values");
  }
  return list;
}

// Runs the object's validate(), reporting a failure as a SerializationError.
template <class T>
T validated(T object, const char* what) {
  try {
    validate(object);
  } catch (const std::invalid_argument& e) {
    throw SerializationError(std::string(what) + ": " + e.what());
  }
  return object;
}

void expect_end(const ByteReader& r, const char* what) {
  if (r.remaining() != 0) {
    throw SerializationError(std::string(what) + ": " + std::to_string(r.remaining()) +
                             " unexpected bytes after the payload");
  }
}

}  // namespace

std::vector<std::byte> serialize(const VectorField& f) {
  ByteWriter w;
  w.pod(f.dims);
  w.pod(f.origin);
  w.pod(f.spacing);
  w.array(f.samples);
  return frame(kFieldMagic, std::move(w.buffer()));
}

VectorField deserialize_vector_field(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kFieldMagic, bytes, "vector field"));
  VectorField f;
  f.dims = r.pod<glm::ivec3>("dims");
  f.origin = r.pod<glm::vec3>("origin");
  f.spacing = r.pod<glm::vec3>("spacing");
  f.samples = r.array<glm::vec3>("samples");
  expect_end(r, "vector field");
  return validated(std::move(f), "vector field");
}

std::vector<std::byte> serialize(const LineSet& s) {
  ByteWriter w;
  w.array(s.positions);
  w.array(s.offsets);
  w.array(s.normals);
  write_attributes(w, s.vertex_attributes);
  write_attributes(w, s.line_attributes);
  return frame(kLinesMagic, std::move(w.buffer()));
}

LineSet deserialize_line_set(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kLinesMagic, bytes, "line set"));
  LineSet s;
  s.positions = r.array<glm::vec3>("positions");
  s.offsets = r.array<std::uint32_t>("offsets");
  s.normals = r.array<glm::vec3>("normals");
  s.vertex_attributes = read_attributes(r);
  s.line_attributes = read_attributes(r);
  expect_end(r, "line set");
  return validated(std::move(s), "line set");
}

namespace {

void write_mesh(ByteWriter& w, const Mesh& m) {
  w.array(m.positions);
  w.array(m.normals);
  w.array(m.ring_of_vertex);
  w.array(m.indices);
  w.array(m.ring_line);
  w.array(m.ring_center);
  w.array(m.ring_normal);
  w.array(m.ring_binormal);
  w.array(m.ring_t);
  w.array(m.ring_value);
  w.array(m.ring_color);
  w.array(m.ring_radius);
  w.array(m.ring_opacity);
  w.array(m.ring_ao);
  w.array(m.ring_occlusion);
  w.array(m.ring_arc_length);
  w.u32(m.closed ? 1u : 0u);
  w.array(m.chunks);
}

Mesh read_mesh(ByteReader& r) {
  Mesh m;
  m.positions = r.array<glm::vec3>("positions");
  m.normals = r.array<glm::vec3>("normals");
  m.ring_of_vertex = r.array<std::uint32_t>("ring_of_vertex");
  m.indices = r.array<std::uint32_t>("indices");
  m.ring_line = r.array<std::uint32_t>("ring_line");
  m.ring_center = r.array<glm::vec3>("ring_center");
  m.ring_normal = r.array<glm::vec3>("ring_normal");
  m.ring_binormal = r.array<glm::vec3>("ring_binormal");
  m.ring_t = r.array<float>("ring_t");
  m.ring_value = r.array<float>("ring_value");
  m.ring_color = r.array<float>("ring_color");
  m.ring_radius = r.array<float>("ring_radius");
  m.ring_opacity = r.array<float>("ring_opacity");
  m.ring_ao = r.array<float>("ring_ao");
  m.ring_occlusion = r.array<std::array<float, 6>>("ring_occlusion");
  m.ring_arc_length = r.array<float>("ring_arc_length");
  m.closed = r.u32("closed") != 0;
  m.chunks = r.array<MeshChunk>("chunks");
  return m;
}

void write_material(ByteWriter& w, const Material& m) {
  w.string(m.colormap);
  w.array(m.colormap_points);
  w.u32(static_cast<std::uint32_t>(m.colormap_space));
  w.u32(m.color ? 1u : 0u);
  w.pod(m.color.value_or(glm::vec3(0.f)));
  w.f32(m.roughness);
  w.u32(m.transparent ? 1u : 0u);
  w.f32(m.sigma);
  w.f32(m.alpha);
  w.array(m.opacity_map);
  w.f32(m.ao_strength);
  w.array(m.ao_opacity_map);
  w.u32(std::uint32_t(m.stripes));
  w.u32(std::uint32_t(m.time_stripes));
  w.f32(m.stripe_width);
  w.pod(m.value_window);
  w.pod(m.opacity_window);
}

Material read_material(ByteReader& r) {
  Material m;
  m.colormap = r.string("colormap");
  m.colormap_points = r.array<float>("colormap points");
  const std::uint32_t space = r.u32("colormap space");
  if (space > static_cast<std::uint32_t>(ColormapSpace::Diverging)) throw SerializationError("colormap space " + std::to_string(space) + " is unknown");
  m.colormap_space = static_cast<ColormapSpace>(space);
  const bool has_color = r.u32("colour flag") != 0;
  const glm::vec3 color = r.pod<glm::vec3>("colour");
  if (has_color) m.color = color;
  m.roughness = r.f32("roughness");
  m.transparent = r.u32("transparent") != 0;
  m.sigma = r.f32("sigma");
  m.alpha = r.f32("alpha");
  m.opacity_map = r.array<float>("opacity map");
  m.ao_strength = r.f32("AO strength");
  m.ao_opacity_map = r.array<float>("AO opacity map");
  m.stripes = int(std::min<std::uint32_t>(r.u32("stripes"), 1u << 20));
  m.time_stripes = int(std::min<std::uint32_t>(r.u32("time stripes"), 1u << 20));
  m.stripe_width = r.f32("stripe width");
  m.value_window = r.pod<glm::vec2>("value window");
  m.opacity_window = r.pod<glm::vec2>("opacity window");
  return m;
}

void write_table(ByteWriter& w, const OpacityTable& t) {
  w.array(t.values);
  w.f32(t.period);
  w.f32(t.cycles);
}

OpacityTable read_table(ByteReader& r) {
  OpacityTable t;
  t.values = r.array<float>("opacity table");
  t.period = r.f32("opacity table period");
  t.cycles = r.f32("opacity table cycles");
  return t;
}

void write_texture(ByteWriter& w, const InflowTexture& t) {
  w.u32(std::uint32_t(t.width));
  w.u32(std::uint32_t(t.height));
  w.array(t.texels);
}

InflowTexture read_texture(ByteReader& r, const std::string& what) {
  InflowTexture t;
  t.width = int(std::min<std::uint32_t>(r.u32("texture width"), 1u << 20));
  t.height = int(std::min<std::uint32_t>(r.u32("texture height"), 1u << 20));
  t.texels = r.array<glm::vec4>("texels");
  if (t.texels.size() != std::size_t(t.width) * std::size_t(t.height))
    throw SerializationError(what + " does not hold width x height texels");
  return t;
}

// The inflow textures and the rest of the volume's look (core/volume_look.h).
void write_inflow(ByteWriter& w, const std::vector<SurfaceInflow>& inflow, const VolumeLook& look) {
  w.u32(std::uint32_t(inflow.size()));
  for (const SurfaceInflow& f : inflow) {
    w.u32(f.surface);
    write_texture(w, f.texture);
  }
  w.f32(look.density);
  write_table(w, look.table);
  w.f32(look.age_from);
  w.f32(look.age_to);
  write_texture(w, look.detail);
  w.pod(look.detail_tiles);
  w.u32(std::uint32_t(look.detail_mode));
  write_table(w, look.detail_table);
}

void read_inflow(ByteReader& r, std::vector<SurfaceInflow>& inflow, VolumeLook& look, const char* what) {
  const std::uint32_t n = r.u32("inflow texture count");
  if (n > 255) throw SerializationError(std::string(what) + ": " + std::to_string(n) + " inflow textures (at most one per surface id)");
  for (std::uint32_t i = 0; i < n; ++i) {
    SurfaceInflow f;
    f.surface = std::uint8_t(std::min<std::uint32_t>(r.u32("inflow surface"), 255));
    f.texture = read_texture(r, std::string(what) + ": inflow texture " + std::to_string(i));
    if (f.texture.width < 1 || f.texture.height < 1) throw SerializationError(std::string(what) + ": inflow texture " + std::to_string(i) + " is empty");
    inflow.push_back(std::move(f));
  }
  look.density = r.f32("volume density");
  look.table = read_table(r);
  look.age_from = r.f32("release age");
  look.age_to = r.f32("release age");
  look.detail = read_texture(r, std::string(what) + ": detail texture");
  look.detail_tiles = r.pod<glm::vec2>("detail tiles");
  const std::uint32_t mode = r.u32("detail mode");
  if (mode > std::uint32_t(DetailMode::Over)) throw SerializationError(std::string(what) + ": detail mode " + std::to_string(mode) + " is unknown");
  look.detail_mode = DetailMode(mode);
  look.detail_table = read_table(r);
  try {
    validate(look);
  } catch (const std::invalid_argument& e) {
    throw SerializationError(std::string(what) + ": " + e.what());
  }
}

void write_line_style(ByteWriter& w, const LineStyle& y) {
  w.f32(y.width);
  w.u32(y.world_width ? 1u : 0u);
  w.u32(std::uint32_t(y.halo));
  w.f32(y.halo_ratio);
  w.pod(y.halo_color);
  w.f32(y.halo_depth);
  const LineShading& k = y.shading;
  for (float x : {k.ambient, k.diffuse, k.diffuse_exponent, k.specular, k.shininess}) w.f32(x);
  w.u32(std::uint32_t(k.texture_size));
}

LineStyle read_line_style(ByteReader& r) {
  LineStyle y;
  y.width = r.f32("line width");
  y.world_width = r.u32("world width flag") != 0;
  const std::uint32_t halo = r.u32("halo mode");
  if (halo > std::uint32_t(HaloMode::Colored)) throw SerializationError("halo mode " + std::to_string(halo) + " is unknown");
  y.halo = HaloMode(halo);
  y.halo_ratio = r.f32("halo ratio");
  y.halo_color = r.pod<glm::vec3>("halo colour");
  y.halo_depth = r.f32("halo depth");
  LineShading& k = y.shading;
  for (float* x : {&k.ambient, &k.diffuse, &k.diffuse_exponent, &k.specular, &k.shininess}) *x = r.f32("line shading");
  k.texture_size = int(r.u32("line shading texture size"));
  return y;
}

}  // namespace

std::vector<std::byte> serialize(const Scene& scene) {
  ByteWriter w;
  w.u64(scene.version);
  w.u32(std::uint32_t(scene.surfaces.size()));
  for (const Surface& s : scene.surfaces) {
    write_mesh(w, s.mesh);
    const DistanceTable& t = s.distance_table;
    w.u32(std::uint32_t(t.size));
    w.u32(std::uint32_t(t.layers));
    w.f32(t.radius);
    w.array(t.layer_values);
    w.array(t.distances);
    write_material(w, s.material);
  }
  w.u32(std::uint32_t(scene.lines.size()));
  for (const LineSurface& s : scene.lines) {
    const LineGeometry& g = s.lines;
    w.array(g.positions);
    w.array(g.offsets);
    w.array(g.color_value);
    w.array(g.opacity_value);
    w.array(g.arc_length);
    w.array(g.occlusion);
    write_material(w, s.material);
    write_line_style(w, s.style);
  }
  w.u32(scene.lighting.headlight ? 1u : 0u);
  w.array(scene.lighting.lights);
  w.u32(scene.domain.empty ? 0u : 1u);
  w.pod(scene.domain.lo);
  w.pod(scene.domain.hi);
  w.u32(scene.flow_surfaces);
  w.u32(scene.implicit ? 1u : 0u);
  if (scene.implicit) {
    const ImplicitVolume& v = *scene.implicit;
    w.pod(v.dims);
    w.pod(v.origin);
    w.pod(v.spacing);
    w.array(v.surface);
    w.array(v.flag);
    w.array(v.u);
    w.array(v.v);
    w.array(v.time);
    w.array(v.max_speed);
    w.string(v.mean_of);
    w.array(v.mean);
  }
  write_inflow(w, scene.inflow, scene.volume_look);
  for (const ValueRange* v : {&scene.color_range, &scene.opacity_range}) {
    w.string(v->attribute);
    w.f32(v->min), w.f32(v->max), w.f32(v->robust_lo), w.f32(v->robust_hi);
  }
  return frame(kSceneMagic, std::move(w.buffer()));
}

Scene deserialize_scene(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kSceneMagic, bytes, "scene"));
  Scene scene;
  scene.version = r.u64("version");
  const std::uint32_t n = r.u32("surface count");
  if (n > r.remaining()) throw SerializationError("scene: surface count " + std::to_string(n) + " is absurd");
  for (std::uint32_t i = 0; i < n; ++i) {
    Surface s;
    s.mesh = read_mesh(r);
    DistanceTable& t = s.distance_table;
    t.size = int(r.u32("table size"));
    t.layers = int(r.u32("table layers"));
    t.radius = r.f32("table radius");
    t.layer_values = r.array<float>("table layer values");
    t.distances = r.array<float>("table distances");
    s.material = read_material(r);
    scene.surfaces.push_back(std::move(s));
  }
  const std::uint32_t line_surfaces = r.u32("line surface count");
  if (line_surfaces > r.remaining()) throw SerializationError("scene: line surface count " + std::to_string(line_surfaces) + " is absurd");
  for (std::uint32_t i = 0; i < line_surfaces; ++i) {
    LineSurface s;
    LineGeometry& g = s.lines;
    g.positions = r.array<glm::vec3>("line positions");
    g.offsets = r.array<std::uint32_t>("line offsets");
    g.color_value = r.array<float>("line colour values");
    g.opacity_value = r.array<float>("line opacity values");
    g.arc_length = r.array<float>("line arc lengths");
    g.occlusion = r.array<std::array<float, 6>>("line occlusion");
    s.material = read_material(r);
    s.style = read_line_style(r);
    scene.lines.push_back(std::move(s));
  }
  scene.lighting.headlight = r.u32("headlight") != 0;
  scene.lighting.lights = r.array<PointLight>("lights");
  scene.domain.empty = r.u32("domain flag") == 0;
  scene.domain.lo = r.pod<glm::vec3>("domain");
  scene.domain.hi = r.pod<glm::vec3>("domain");
  scene.flow_surfaces = r.u32("flow surface count");
  if (r.u32("implicit flag") != 0) {
    ImplicitVolume v;
    v.dims = r.pod<glm::ivec3>("implicit dims");
    v.origin = r.pod<glm::vec3>("implicit origin");
    v.spacing = r.pod<glm::vec3>("implicit spacing");
    v.surface = r.array<std::uint8_t>("implicit surfaces");
    v.flag = r.array<std::uint8_t>("implicit flags");
    v.u = r.array<std::uint16_t>("implicit u");
    v.v = r.array<std::uint16_t>("implicit v");
    v.time = r.array<float>("implicit times");
    v.max_speed = r.array<float>("implicit max speeds");
    v.mean_of = r.string("implicit mean's scalar");
    v.mean = r.array<float>("implicit means");
    // Checked before the sample count is formed from them (it must not overflow).
    if (v.dims.x < 2 || v.dims.y < 2 || v.dims.z < 2 || v.dims.x > 4096 || v.dims.y > 4096 || v.dims.z > 4096)
      throw SerializationError("scene: an implicit volume's dims must be 2..4096 an axis");
    const std::size_t n = v.samples();
    if (v.surface.size() != n || v.flag.size() != n || v.u.size() != n || v.v.size() != n || v.time.size() != n || (!v.max_speed.empty() && v.max_speed.size() != n) ||
        (!v.mean.empty() && v.mean.size() != n) || v.mean.empty() != v.mean_of.empty())
      throw SerializationError("scene: the implicit volume's arrays do not hold one value per sample");
    scene.implicit = std::move(v);
  }
  read_inflow(r, scene.inflow, scene.volume_look, "scene");
  for (ValueRange* v : {&scene.color_range, &scene.opacity_range}) {
    v->attribute = r.string("value range attribute");
    v->min = r.f32("value range"), v->max = r.f32("value range"), v->robust_lo = r.f32("value range"), v->robust_hi = r.f32("value range");
  }
  if (scene.flow_surfaces > scene.surfaces.size())
    throw SerializationError("scene: " + std::to_string(scene.flow_surfaces) + " flow surfaces of " + std::to_string(scene.surfaces.size()));
  expect_end(r, "scene");
  return validated(std::move(scene), "scene");
}

std::vector<std::byte> serialize(const SceneStyle& style) {
  ByteWriter w;
  w.u64(style.version);
  w.pod(style.view);
  w.u32(style.lighting.headlight ? 1u : 0u);
  w.array(style.lighting.lights);
  w.u32(std::uint32_t(style.surfaces.size()));
  for (const Material& m : style.surfaces) write_material(w, m);
  w.u32(std::uint32_t(style.lines.size()));
  for (std::size_t i = 0; i < style.lines.size(); ++i) {
    write_material(w, style.lines[i]);
    write_line_style(w, style.line_styles[i]);
  }
  write_inflow(w, style.inflow, style.volume_look);
  return frame(kStyleMagic, std::move(w.buffer()));
}

SceneStyle deserialize_scene_style(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kStyleMagic, bytes, "style"));
  SceneStyle s;
  s.version = r.u64("version");
  s.view = r.pod<RenderStyle>("render style");
  s.lighting.headlight = r.u32("headlight") != 0;
  s.lighting.lights = r.array<PointLight>("lights");
  const std::uint32_t n = r.u32("surface count");
  if (n > r.remaining()) throw SerializationError("style: surface count " + std::to_string(n) + " is absurd");
  for (std::uint32_t i = 0; i < n; ++i) s.surfaces.push_back(read_material(r));
  const std::uint32_t lines = r.u32("line surface count");
  if (lines > r.remaining()) throw SerializationError("style: line surface count " + std::to_string(lines) + " is absurd");
  for (std::uint32_t i = 0; i < lines; ++i) {
    s.lines.push_back(read_material(r));
    s.line_styles.push_back(read_line_style(r));
  }
  read_inflow(r, s.inflow, s.volume_look, "style");
  expect_end(r, "style");
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw SerializationError(std::string("style: ") + e.what());
  }
  return s;
}

}  // namespace fc
