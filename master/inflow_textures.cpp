#include "master/inflow_textures.h"

#include <stdexcept>
#include <string>

#include "config/config_error.h"
#include "master/io/image_file.h"

namespace fc {

namespace {

// An image's rows run top to bottom; a texture's v rows from 0 (the bottom) up.
InflowTexture texture_of(const Image& image) {
  InflowTexture t{image.width, image.height, std::vector<glm::vec4>(image.pixels.size())};
  for (int j = 0; j < t.height; ++j)
    for (int i = 0; i < t.width; ++i) t.at(i, j) = image.at(i, t.height - 1 - j);
  return t;
}

OpacityTable table_of(const OpacityTableSpec& s) {
  return OpacityTable{s.values.empty() ? opacity_table(s.name) : s.values, s.period, s.cycles};
}

}  // namespace

std::vector<SurfaceInflow> inflow_textures(const ImplicitParams& p) {
  std::vector<SurfaceInflow> out;
  for (std::size_t i = 0; i < p.inflow.size(); ++i) {
    const InflowSpec& s = p.inflow[i];
    if (s.image.empty()) {
      out.push_back({s.surface, make_inflow_texture(s)});
      continue;
    }
    InflowTexture image;
    try {
      image = texture_of(read_image(s.image));
    } catch (const std::exception& e) {
      throw ConfigError("/implicit/inflow/" + std::to_string(i) + "/image", e.what());
    }
    out.push_back({s.surface, make_inflow_texture(s, &image)});
  }
  return out;
}

const InflowTexture* inflow_of(const std::vector<SurfaceInflow>& inflow, std::uint8_t id) {
  for (const SurfaceInflow& f : inflow)
    if (f.surface == id) return &f.texture;
  return nullptr;
}

VolumeLook volume_look(const ImplicitParams& p) {
  VolumeLook look;
  look.density = p.density;
  if (p.animation) look.table = table_of(*p.animation);
  if (p.age) look.age_from = p.age->x, look.age_to = p.age->y;
  if (p.detail) {
    const DetailSpec& d = *p.detail;
    look.detail = detail_pattern(d.pattern, d.size, d.colour, d.cells);
    look.detail_tiles = d.tiles;
    look.detail_mode = d.mode;
    if (d.animation) look.detail_table = table_of(*d.animation);
  }
  return look;
}

}  // namespace fc
