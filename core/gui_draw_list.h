#pragma once
// A front end's 2D drawing (the operator console) as plain data, so the renderer can draw it
// into a window, a headless image or the CAVE panel's texture without knowing the GUI library:
// triangles with a texture coordinate and a colour each, drawn in commands that each clip to a
// rectangle, over one texture (the font atlas, white at its `white_uv`).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/vector_int2.hpp>

namespace fc {

struct GuiVertex {
  glm::vec2 position;  // pixels, from the top left
  glm::vec2 uv;
  std::uint32_t rgba;  // 8 bits each, red in the lowest byte, sRGB, straight alpha
};

struct GuiCommand {
  glm::vec4 clip;  // x0, y0, x1, y1 in pixels from the top left
  std::uint32_t first_index = 0, index_count = 0;
};

struct GuiFontAtlas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::uint64_t version = 0;  // a renderer uploads each version once
};

struct GuiDrawList {
  glm::ivec2 size{0};  // the target's pixels
  std::vector<GuiVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<GuiCommand> commands;
  std::shared_ptr<const GuiFontAtlas> font;
  bool empty() const { return commands.empty(); }
};

// The console on a panel in the room (--console room): its drawing and where the panel is,
// room coordinates of its corners (bottom left, bottom right, top right, top left).
struct RoomPanelImage {
  std::shared_ptr<const GuiDrawList> gui;
  std::array<glm::vec3, 4> corners{};
};

}  // namespace fc
