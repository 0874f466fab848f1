#include "PolygonView.h"

#include "MBUtils.h"

std::string polygonViewSpec(const XYPolygon& poly, const std::string& label,
                            const PolygonStyle& style, int precision) {
  std::string s = poly.get_spec_pts(precision);
  auto add = [&s](const char* key, const std::string& value) {
    if (!value.empty()) s += std::string(",") + key + "=" + value;
  };
  auto num = [&add](const char* key, double value) {
    if (value >= 0) add(key, doubleToStringX(value, 3));
  };
  add("label", label);
  add("label_color", style.label_color);
  add("edge_color", style.edge_color);
  add("vertex_color", style.vertex_color);
  add("fill_color", style.fill_color);
  num("vertex_size", style.vertex_size);
  num("edge_size", style.edge_size);
  num("fill_transparency", style.fill_transparency);
  return s;
}

std::string erasedPolygonSpec(const std::string& label) {
  return "pts={0,0:9,0:0,9},active=false,label=" + label;
}
