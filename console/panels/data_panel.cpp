// Data: the built-in field or a field file (with the files of the current folder), its array
// and time, the dims of built-in fields, or a line file instead.
#include <algorithm>
#include <filesystem>

#include <imgui.h>

#include "console/panel_context.h"

namespace fc {

namespace {
const std::vector<std::string> kBuiltInFields{"tornado", "abc", "uniform", "rotation", "helix"};

bool is_built_in(const std::string& field) { return std::find(kBuiltInFields.begin(), kBuiltInFields.end(), field) != kBuiltInFields.end(); }

// The field and line files of the current folder, by name.
std::vector<std::string> data_files(bool lines) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(".", ec)) {
    const std::string ext = e.path().extension().string();
    const bool field = ext == ".vti" || ext == ".vtk" || ext == ".raw" || ext == ".json";
    const bool line_file = ext == ".vtk" || ext == ".obj";
    if (e.is_regular_file(ec) && (lines ? line_file : field)) out.push_back(e.path().filename().string());
    if (out.size() >= 200) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

void data_panel(PanelContext& c) {
  DataSpec& d = c.spec.data;
  c.memory.files_age += double(ImGui::GetIO().DeltaTime);
  if (c.memory.files_age > 1.0) {  // a directory listing per frame would be I/O in every frame
    c.memory.field_files = data_files(false);
    c.memory.line_files = data_files(true);
    c.memory.files_age = 0.0;
  }
  bool from_lines = !d.lines.empty();
  if (ImGui::RadioButton("trace a field", !from_lines) && from_lines) d.lines.clear();
  track(c, "trace a field");
  ImGui::SameLine();
  if (ImGui::RadioButton("a line file", from_lines) && !from_lines) c.memory.lines_path = c.memory.lines_path.empty() ? "lines.vtk" : c.memory.lines_path;
  track(c, "a line file");
  if (from_lines || (!c.memory.lines_path.empty() && ImGui::IsItemActive())) {
    if (c.memory.lines_path.empty()) c.memory.lines_path = d.lines;
    if (text_field(c, "line file", c.memory.lines_path)) d.lines = c.memory.lines_path;
    const std::vector<std::string>& files = c.memory.line_files;
    std::string chosen = d.lines;
    if (!files.empty() && name_combo(c, "files here##lines", chosen, files)) d.lines = c.memory.lines_path = chosen;
    return;
  }
  std::string built_in = is_built_in(d.field) ? d.field : "(file)";
  std::vector<std::string> fields = kBuiltInFields;
  fields.push_back("(file)");
  if (name_combo(c, "field", built_in, fields)) {
    if (built_in != "(file)") d.field = built_in, d.array.clear();
    else c.memory.field_path = is_built_in(d.field) ? "" : d.field;
  }
  if (is_built_in(d.field) && built_in != "(file)") {
    int dims[3] = {d.dims.x, d.dims.y, d.dims.z};
    if (ImGui::DragInt3("dims", dims, 0.5f, 2, 1024)) d.dims = {dims[0], dims[1], dims[2]};
    track(c, "dims");
    if (d.field == "tornado") {
      ImGui::SliderFloat("time", &d.time, 0.f, 10.f, "%.2f");
      track(c, "time");
    }
    return;
  }
  if (c.memory.field_path.empty() && !is_built_in(d.field)) c.memory.field_path = d.field;
  if (text_field(c, "field file", c.memory.field_path) && !c.memory.field_path.empty()) d.field = c.memory.field_path;
  const std::vector<std::string>& files = c.memory.field_files;
  std::string chosen = d.field;
  if (!files.empty() && name_combo(c, "files here", chosen, files)) d.field = c.memory.field_path = chosen;
  text_field(c, "array (empty: the vectors)", d.array);
  ImGui::Checkbox("NaN vectors read as zero", &d.nan_as_zero);
  track(c, "NaN vectors read as zero");
}

}  // namespace fc
