#include "PolygonView.h"

#include "MBUtils.h"

const std::vector<std::string>& PolygonStyle::fields() {
  static const std::vector<std::string> names = {"label_color",      "edge_color",  "vertex_color",
                                                 "fill_color",       "vertex_size", "edge_size",
                                                 "fill_transparency"};
  return names;
}

namespace {
// The size fields by name, nullptr for a color field.
template <class Style>
auto sizeField(Style& s, const std::string& field) -> decltype(&s.vertex_size) {
  if (field == "vertex_size") return &s.vertex_size;
  if (field == "edge_size") return &s.edge_size;
  if (field == "fill_transparency") return &s.fill_transparency;
  return nullptr;
}

template <class Style>
auto colorField(Style& s, const std::string& field) -> decltype(&s.fill_color) {
  if (field == "label_color") return &s.label_color;
  if (field == "edge_color") return &s.edge_color;
  if (field == "vertex_color") return &s.vertex_color;
  if (field == "fill_color") return &s.fill_color;
  return nullptr;
}
}  // namespace

bool PolygonStyle::set(const std::string& field, const std::string& value) {
  if (auto* size = sizeField(*this, field)) return setDoubleOnString(*size, value);
  if (auto* color = colorField(*this, field)) return *color = value, true;
  return false;
}

std::string PolygonStyle::text(const std::string& field) const {
  if (auto* size = sizeField(*this, field)) return *size < 0 ? "" : doubleToStringX(*size, 3);
  if (auto* color = colorField(*this, field)) return *color;
  return "";
}

std::string polygonViewSpec(const XYPolygon& poly, const std::string& label,
                            const PolygonStyle& style, int precision) {
  std::string s = poly.get_spec_pts(precision);
  if (!label.empty()) s += ",label=" + label;
  for (const std::string& field : PolygonStyle::fields()) {
    const std::string value = style.text(field);
    if (!value.empty()) s += "," + field + "=" + value;
  }
  return s;
}

std::string erasedPolygonSpec(const std::string& label) {
  return "pts={0,0:9,0:0,9},active=false,label=" + label;
}
