#include "console/console.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <imgui.h>

#include "config/config_error.h"
#include "console/panel_context.h"

namespace fc {

struct Console::Impl {
  ImFontAtlas fonts;
  ImGuiContext* context = nullptr;
  std::shared_ptr<const GuiFontAtlas> atlas;
  Memory memory;
  std::map<std::string, glm::vec4> rects;
  std::vector<std::string> log;
  std::optional<ConsolePanel> select;
  nlohmann::json last_edit;
  float scale = 1.f;
  std::uint64_t frames = 0;
};

namespace {
// ImGui's key indices are ours (GuiKey): io.KeysDown[k] for k < kGuiKeyCount.
void map_keys(ImGuiIO& io) {
  const std::pair<ImGuiKey, GuiKey> keys[] = {
      {ImGuiKey_Tab, kGuiTab},       {ImGuiKey_LeftArrow, kGuiLeft},  {ImGuiKey_RightArrow, kGuiRight}, {ImGuiKey_UpArrow, kGuiUp},
      {ImGuiKey_DownArrow, kGuiDown}, {ImGuiKey_PageUp, kGuiPageUp}, {ImGuiKey_PageDown, kGuiPageDown}, {ImGuiKey_Home, kGuiHome},
      {ImGuiKey_End, kGuiEnd},       {ImGuiKey_Insert, kGuiInsert},  {ImGuiKey_Delete, kGuiDelete},    {ImGuiKey_Backspace, kGuiBackspace},
      {ImGuiKey_Space, kGuiSpace},   {ImGuiKey_Enter, kGuiEnter},    {ImGuiKey_Escape, kGuiEscape},    {ImGuiKey_KeyPadEnter, kGuiEnter},
      {ImGuiKey_A, kGuiA},           {ImGuiKey_C, kGuiC},            {ImGuiKey_V, kGuiV},              {ImGuiKey_X, kGuiX},
      {ImGuiKey_Y, kGuiY},           {ImGuiKey_Z, kGuiZ}};
  for (const auto& [imgui_key, ours] : keys) io.KeyMap[imgui_key] = int(ours);
}

void feed(ImGuiIO& io, const GuiInput& in) {
  io.MousePos = in.mouse.x >= 0.f && in.mouse.y >= 0.f ? ImVec2(in.mouse.x, in.mouse.y) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[std::size_t(b)];
  io.MouseWheel = in.wheel;
  for (int k = 0; k < int(kGuiKeyCount); ++k) io.KeysDown[k] = in.held(GuiKey(k));
  io.KeyCtrl = in.ctrl, io.KeyShift = in.shift, io.KeyAlt = in.alt, io.KeySuper = false;
  if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
}

GuiDrawList draw_list_of(const ImDrawData& d, glm::ivec2 size, std::shared_ptr<const GuiFontAtlas> font) {
  GuiDrawList out;
  out.size = size;
  out.font = std::move(font);
  for (int l = 0; l < d.CmdListsCount; ++l) {
    const ImDrawList& list = *d.CmdLists[l];
    const std::uint32_t base = std::uint32_t(out.vertices.size());
    for (const ImDrawVert& v : list.VtxBuffer) out.vertices.push_back({{v.pos.x - d.DisplayPos.x, v.pos.y - d.DisplayPos.y}, {v.uv.x, v.uv.y}, v.col});
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback || cmd.ElemCount == 0) continue;
      GuiCommand g;
      g.clip = {cmd.ClipRect.x - d.DisplayPos.x, cmd.ClipRect.y - d.DisplayPos.y, cmd.ClipRect.z - d.DisplayPos.x, cmd.ClipRect.w - d.DisplayPos.y};
      g.first_index = std::uint32_t(out.indices.size());
      g.index_count = cmd.ElemCount;
      for (unsigned i = 0; i < cmd.ElemCount; ++i) out.indices.push_back(base + cmd.VtxOffset + list.IdxBuffer[int(cmd.IdxOffset + i)]);
      out.commands.push_back(g);
    }
  }
  return out;
}

}  // namespace

Console::Console(float scale) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.scale = scale;
  ImFontConfig font;
  font.SizePixels = std::round(13.f * scale);
  m.fonts.AddFontDefault(&font);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  m.fonts.GetTexDataAsRGBA32(&pixels, &w, &h);
  auto atlas = std::make_shared<GuiFontAtlas>();
  atlas->width = w, atlas->height = h;
  atlas->rgba.assign(pixels, pixels + std::size_t(w) * std::size_t(h) * 4);
  atlas->version = 1;
  m.atlas = std::move(atlas);
  m.fonts.SetTexID(reinterpret_cast<ImTextureID>(std::intptr_t(1)));
  m.context = ImGui::CreateContext(&m.fonts);
  ImGui::SetCurrentContext(m.context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing written beside the user's files
  io.LogFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  map_keys(io);
  ImGui::StyleColorsDark();
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui::GetStyle().Alpha = 0.95f;
}

Console::~Console() {
  ImGui::SetCurrentContext(impl_->context);
  ImGui::DestroyContext(impl_->context);
}

void Console::select(ConsolePanel panel) { impl_->select = panel; }

std::optional<glm::vec4> Console::item_rect(const std::string& id) const {
  const auto it = impl_->rects.find(id);
  if (it == impl_->rects.end()) return std::nullopt;
  return it->second;
}

const std::vector<std::string>& Console::log() const { return impl_->log; }

void Console::say(const std::string& message) {
  impl_->log.push_back(message);
  if (impl_->log.size() > 200) impl_->log.erase(impl_->log.begin());
}

void Console::show_outcome(const nlohmann::json& o) {
  if (o.value("status", "") == "refused") say("refused: " + o.value("path", "/") + ": " + o.value("error", ""));
}

ConsoleFrame Console::frame(const ConsoleState& state, const GuiInput& input, glm::ivec2 size, float dt) {
  Impl& m = *impl_;
  ImGui::SetCurrentContext(m.context);
  // Tab bars and windows lay out over their first frame: a first image (headless captures
  // are often one frame) is drawn after a frame without input.
  if (m.frames++ == 0) {
    const std::optional<ConsolePanel> select = m.select;
    frame_once(state, GuiInput{}, size, dt);
    m.select = select;
  }
  m.memory.frame_ms.push_back(float(state.frame_ms));
  if (m.memory.frame_ms.size() > 120) m.memory.frame_ms.erase(m.memory.frame_ms.begin());
  return frame_once(state, input, size, dt);
}

ConsoleFrame Console::frame_once(const ConsoleState& state, const GuiInput& input, glm::ivec2 size, float dt) {
  Impl& m = *impl_;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(std::max(size.x, 1)), float(std::max(size.y, 1)));
  io.DeltaTime = dt > 0.f ? std::min(dt, 1.f) : 1.f / 60.f;
  feed(io, input);
  m.rects.clear();

  ConsoleFrame out;
  SceneSpec edited = state.spec;
  PanelContext c{edited, state, out.actions, m.log, m.memory, m.rects};
  ImGui::NewFrame();
  const float width = std::min(io.DisplaySize.x, 470.f * m.scale);
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y), ImGuiCond_Always);
  if (ImGui::Begin("flowcave", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse)) {
    if (state.rebuilding) {
      const float share = state.progress_total > 0 ? float(state.progress_done) / float(state.progress_total) : 0.f;
      ImGui::ProgressBar(share, ImVec2(-80.f * m.scale, 0), ("rebuilding: " + (state.progress_stage.empty() ? std::string("waiting") : state.progress_stage)).c_str());
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) edited = state.built_spec;  // back to the scene drawn
      track(c, "Cancel");
    } else {
      ImGui::Text("scene v%llu, style v%llu, %.1f ms/frame", static_cast<unsigned long long>(state.scene_version),
                  static_cast<unsigned long long>(state.style_version), state.frame_ms);
    }
    if (ImGui::BeginTabBar("panels")) {
      using Panel = void (*)(PanelContext&);
      const Panel panels[kConsolePanelCount] = {data_panel, seeds_panel, tracing_panel, filters_panel, glyphs_panel, colour_panel, appearance_panel, view_panel, volume_panel};
      for (int p = 0; p < kConsolePanelCount; ++p) {
        const ImGuiTabItemFlags flags = m.select && int(*m.select) == p ? ImGuiTabItemFlags_SetSelected : 0;
        const bool open = ImGui::BeginTabItem(kConsolePanelNames[p], nullptr, flags);
        track(c, std::string("tab/") + kConsolePanelNames[p]);
        if (open) {
          ImGui::PushID(p);
          panels[p](c);
          ImGui::PopID();
          ImGui::EndTabItem();
        }
      }
      ImGui::EndTabBar();
    }
    m.select.reset();
    if (!m.log.empty()) {
      ImGui::Separator();
      const std::size_t from = m.log.size() > 4 ? m.log.size() - 4 : 0;
      for (std::size_t i = from; i < m.log.size(); ++i) ImGui::TextColored(ImVec4(1.f, 0.55f, 0.4f, 1.f), "%s", m.log[i].c_str());
    }
  }
  ImGui::End();
  ImGui::Render();
  out.wants_mouse = io.WantCaptureMouse;
  out.wants_keyboard = io.WantCaptureKeyboard || io.WantTextInput;
  out.draw = draw_list_of(*ImGui::GetDrawData(), size, m.atlas);
  if (edited != state.spec) {
    out.edit = spec_patch(state.spec, edited);
    if (out.edit.empty()) out.edit = nullptr;
  }
  return out;
}

// ----- widgets shared by the panels

void track(PanelContext& c, std::string_view id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  c.rects[std::string(id)] = {a.x, a.y, b.x, b.y};
}

void track_next_frame(PanelContext& c, std::string_view id) {
  const ImVec2 a = ImGui::GetCursorScreenPos();
  c.rects[std::string(id)] = {a.x, a.y, a.x + ImGui::CalcItemWidth(), a.y + ImGui::GetFrameHeight()};
}

bool name_combo(PanelContext& c, const char* label, std::string& value, const std::vector<std::string>& names) {
  bool changed = false;
  track_next_frame(c, label);
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& n : names) {
      if (ImGui::Selectable(n.c_str(), n == value)) value = n, changed = true;
      track(c, std::string(label) + "/" + n);
    }
    ImGui::EndCombo();
  }
  return changed;
}

bool text_field(PanelContext& c, const char* label, std::string& value) {
  char buffer[1024];
  const std::size_t n = std::min(value.size(), sizeof buffer - 1);
  value.copy(buffer, n);
  buffer[n] = 0;
  const bool entered = ImGui::InputText(label, buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  track(c, label);
  if (entered) value = buffer;
  return entered;
}

void histogram(const std::vector<float>& values, float lo, float hi, int bins, float height) {
  std::vector<float> counts(std::size_t(std::max(bins, 1)), 0.f);
  if (hi > lo)
    for (float v : values)
      if (std::isfinite(v) && v >= lo && v <= hi) counts[std::min(std::size_t((v - lo) / (hi - lo) * float(bins)), counts.size() - 1)] += 1.f;
  ImGui::PlotHistogram("##histogram", counts.data(), int(counts.size()), 0, nullptr, 0.f, FLT_MAX, ImVec2(ImGui::CalcItemWidth(), height));
}

bool curve_editor(PanelContext& c, const char* id, std::vector<float>& values, float height, const std::vector<float>* histogram_values) {
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::CalcItemWidth();
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(30, 32, 40, 255));
  if (histogram_values && !histogram_values->empty()) {  // the attribute's histogram under the curve
    const int bins = 48;
    std::vector<float> counts(bins, 0.f);
    for (float v : *histogram_values)
      if (std::isfinite(v)) counts[std::size_t(std::clamp(int(v * float(bins)), 0, bins - 1))] += 1.f;
    const float top = std::max(1.f, *std::max_element(counts.begin(), counts.end()));
    for (int b = 0; b < bins; ++b)
      draw.AddRectFilled(ImVec2(origin.x + width * float(b) / float(bins), origin.y + height * (1.f - counts[std::size_t(b)] / top)),
                         ImVec2(origin.x + width * float(b + 1) / float(bins), origin.y + height), IM_COL32(70, 74, 90, 255));
  }
  ImGui::InvisibleButton("canvas", ImVec2(width, height));
  track(c, id);
  const std::size_t n = values.size();
  auto point = [&](std::size_t i) {
    return ImVec2(origin.x + width * float(i) / float(std::max<std::size_t>(n - 1, 1)), origin.y + height * (1.f - values[i]));
  };
  for (std::size_t i = 0; i + 1 < n; ++i) draw.AddLine(point(i), point(i + 1), IM_COL32(230, 230, 240, 255), 2.f);
  bool changed = false;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {  // the point nearest the click is dragged
    float best = 1e30f;
    for (std::size_t i = 0; i < n; ++i) {
      const float d = std::abs(point(i).x - mouse.x);
      if (d < best) best = d, c.memory.dragging_point = int(i);
    }
  }
  if (ImGui::IsItemActive() && c.memory.dragging_point >= 0 && std::size_t(c.memory.dragging_point) < n) {
    const float v = std::clamp(1.f - (mouse.y - origin.y) / height, 0.f, 1.f);
    if (values[std::size_t(c.memory.dragging_point)] != v) values[std::size_t(c.memory.dragging_point)] = v, changed = true;
  }
  if (ImGui::IsItemDeactivated()) c.memory.dragging_point = -1;
  for (std::size_t i = 0; i < n; ++i) draw.AddCircleFilled(point(i), 4.f, int(i) == c.memory.dragging_point ? IM_COL32(255, 200, 80, 255) : IM_COL32(250, 250, 255, 255));
  ImGui::PopID();
  return changed;
}

const Attribute* line_attribute(const PanelContext& c, const std::string& name) {
  if (!c.state.line_attributes) return nullptr;
  for (const Attribute& a : *c.state.line_attributes)
    if (a.name == name) return &a;
  return nullptr;
}

std::string float_text(float x) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

}  // namespace fc
