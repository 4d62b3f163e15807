#pragma once
// The keys, mouse and text a front end's window (or the CAVE wand on the console panel) gave
// in one frame, as plain data: what the window layer reads on the main thread and the
// operator console turns into GUI input. Synthetic input in tests is the same struct.
#include <array>
#include <cstdint>
#include <string>

#include <glm/vec2.hpp>

namespace fc {

// Keys the console's widgets use (bits of GuiInput::keys).
enum GuiKey : std::uint32_t {
  kGuiTab, kGuiLeft, kGuiRight, kGuiUp, kGuiDown, kGuiPageUp, kGuiPageDown, kGuiHome, kGuiEnd, kGuiInsert, kGuiDelete,
  kGuiBackspace, kGuiSpace, kGuiEnter, kGuiEscape, kGuiA, kGuiC, kGuiV, kGuiX, kGuiY, kGuiZ, kGuiF1, kGuiKeyCount
};

struct GuiInput {
  glm::vec2 mouse{-1.f};  // pixels from the top left of the console's area; negative: outside it
  std::array<bool, 3> buttons{};  // left, right, middle
  float wheel = 0.f;      // scroll steps this frame (up positive)
  std::uint32_t keys = 0;  // held, bit (1 << GuiKey)
  bool ctrl = false, shift = false, alt = false;
  std::string text;        // UTF-8 characters typed this frame
  bool held(GuiKey k) const { return (keys >> k) & 1u; }
};

}  // namespace fc
