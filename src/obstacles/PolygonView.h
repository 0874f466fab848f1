// VIEW_POLYGON text as the original's obstacle apps and AvoidObstacle behavior post it:
// the vertices, then label, label_color, edge_color, vertex_color, fill_color, vertex_size,
// edge_size and fill_transparency in that order, each only when set (as in the Bo-Alpha
// logs: "pts={..},label=ob_0,label_color=invisible,edge_color=white,vertex_color=green,
// fill_color=invisible,vertex_size=2,edge_size=2,fill_transparency=0.15").
#pragma once

#include <string>
#include <vector>

#include "XYPolygon.h"

struct PolygonStyle {
  std::string label_color;
  std::string edge_color;
  std::string vertex_color;
  std::string fill_color;
  double vertex_size = -1;  // negative: not posted
  double edge_size = -1;
  double fill_transparency = -1;

  // The field names after the label, in posting order.
  static const std::vector<std::string>& fields();
  // Sets one field by name; false for an unknown name or a size that is not a number.
  bool set(const std::string& field, const std::string& value);
  // The field's posted text, "" when unset.
  std::string text(const std::string& field) const;
};

std::string polygonViewSpec(const XYPolygon& poly, const std::string& label,
                            const PolygonStyle& style, int precision = 5);
// The post that takes a drawn polygon off a viewer: "pts={0,0:9,0:0,9},active=false,label=L".
std::string erasedPolygonSpec(const std::string& label);
