// Filters and focus: per-line attributes, each with the histogram of its values across the
// traced lines and a range kept (geometric-flow paper §3.1), and the focus filter the same way.
#include <algorithm>
#include <map>
#include <optional>

#include <imgui.h>

#include "console/panel_context.h"
#include "core/line_filter.h"

namespace fc {

namespace {
const char* op_text(Compare op) {
  switch (op) {
    case Compare::Less: return "<";
    case Compare::LessEqual: return "<=";
    case Compare::Greater: return ">";
    case Compare::GreaterEqual: return ">=";
  }
  return ">=";
}
std::string filter_text(const LineFilter& f) { return f.attribute + op_text(f.op) + float_text(f.value); }

struct Range {
  std::optional<LineFilter> lower, upper;
};

std::vector<std::string> attribute_names(const PanelContext& c) {
  std::vector<std::string> names;
  if (c.state.line_attributes)
    for (const Attribute& a : *c.state.line_attributes) names.push_back(a.name);
  if (names.empty()) names = {"length", "vertex_count", "curvature_min", "curvature_max", "curvature_mean", "torsion_min", "torsion_max", "torsion_mean"};
  return names;
}

// The attribute's histogram and value range, when the session has its values.
void show_histogram(const PanelContext& c, const std::string& name, float& lo, float& hi) {
  if (const Attribute* a = line_attribute(c, name)) {
    lo = a->min, hi = a->max;
    histogram(a->values, lo, hi, 40, 40.f);
  } else {
    ImGui::TextDisabled("(no histogram: the scene came from the cache)");
  }
}
}  // namespace

void filters_panel(PanelContext& c) {
  // The filters as ranges per attribute; ones that do not parse stay as they are.
  std::map<std::string, Range> ranges;
  std::vector<std::string> kept;
  for (const std::string& text : c.spec.filters) {
    try {
      const LineFilter f = parse_line_filter(text);
      Range& r = ranges[f.attribute];
      std::optional<LineFilter>& slot = f.op == Compare::Greater || f.op == Compare::GreaterEqual ? r.lower : r.upper;
      if (slot) kept.push_back(text);
      else slot = f;
    } catch (const std::invalid_argument&) {
      kept.push_back(text);
    }
  }
  bool changed = false;
  ImGui::TextUnformatted("Lines kept: every range must hold.");
  for (const std::string& name : attribute_names(c)) {
    ImGui::PushID(name.c_str());
    Range& r = ranges[name];
    bool on = r.lower || r.upper;
    if (ImGui::Checkbox(name.c_str(), &on)) {
      changed = true;
      if (on) {
        const Attribute* a = line_attribute(c, name);
        r.lower = LineFilter{name, Compare::GreaterEqual, a ? a->min : 0.f};
        r.upper = LineFilter{name, Compare::LessEqual, a ? a->max : 1.f};
      } else {
        r = {};
      }
    }
    track(c, "filter/" + name);
    if (on) {
      float lo = 0.f, hi = 1.f;
      show_histogram(c, name, lo, hi);
      float a = r.lower ? r.lower->value : lo, b = r.upper ? r.upper->value : hi;
      const float speed = std::max(hi - lo, 1e-6f) / 300.f;
      if (ImGui::DragFloatRange2("kept", &a, &b, speed, lo, hi, "%.4g")) {
        changed = true;
        r.lower = LineFilter{name, r.lower ? r.lower->op : Compare::GreaterEqual, a};
        r.upper = LineFilter{name, r.upper ? r.upper->op : Compare::LessEqual, b};
      }
      track(c, "filter/" + name + "/range");
    }
    ImGui::PopID();
  }
  if (changed) {
    std::vector<std::string> filters = kept;
    for (const auto& [name, r] : ranges) {
      if (r.lower) filters.push_back(filter_text(*r.lower));
      if (r.upper) filters.push_back(filter_text(*r.upper));
    }
    c.spec.filters = filters;
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Focus: lines that pass are drawn opaque, the rest are context.");
  std::optional<LineFilter> focus;
  try {
    if (!c.spec.render.focus.empty()) focus = parse_line_filter(c.spec.render.focus);
  } catch (const std::invalid_argument&) {
  }
  bool on = focus.has_value();
  if (ImGui::Checkbox("focus", &on)) {
    const Attribute* a = line_attribute(c, "length");
    c.spec.render.focus = on ? filter_text(LineFilter{"length", Compare::GreaterEqual, a ? (a->min + a->max) / 2 : 0.5f}) : "";
    return;
  }
  track(c, "focus");
  if (!focus) return;
  LineFilter f = *focus;
  std::string attribute = f.attribute;
  if (name_combo(c, "focus attribute", attribute, attribute_names(c))) f.attribute = attribute;
  const NameTable<Compare, 4> ops{{{Compare::Less, "<"}, {Compare::LessEqual, "<="}, {Compare::Greater, ">"}, {Compare::GreaterEqual, ">="}}};
  enum_combo(c, "focus test", f.op, ops);
  float lo = 0.f, hi = 1.f;
  show_histogram(c, f.attribute, lo, hi);
  ImGui::DragFloat("focus value", &f.value, std::max(hi - lo, 1e-6f) / 300.f, lo, hi, "%.4g");
  track(c, "focus value");
  if (!(f == *focus)) c.spec.render.focus = filter_text(f);
}

}  // namespace fc
