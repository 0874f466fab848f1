// XYPolygon: a closed polygon over its vertices (users guide 71.5). The guide's string
// formats only accept convex polygons (string_to_poly); a general simple polygon can be built
// vertex by vertex or with string_to_poly_general, and every query below handles both.
#pragma once

#include <string>

#include "XYSegList.h"

class XYPolygon : public XYSegList {
 public:
  // True with three or more vertices forming a convex polygon (collinear runs allowed,
  // either orientation, no self-crossing).
  bool is_convex() const;
  bool is_clockwise() const;
  // Three or more vertices and no crossing edges.
  bool is_simple() const;

  // Boundary points count as inside.
  bool contains(double x, double y) const;
  bool contains(const XYPolygon& other) const;
  bool intersects(const XYPolygon& other) const;

  // Distance to the boundary: 0 inside or on it.
  double dist_to_poly(double x, double y) const;
  // Distance from (x,y) along heading `ang` to the first edge hit; -1 if none.
  double dist_to_poly(double x, double y, double ang) const;
  // Whether the segment touches the polygon (crosses an edge or lies inside).
  bool seg_intercepts(double x1, double y1, double x2, double y2) const;
  void closest_point_on_poly(double x, double y, double& rx, double& ry) const;

  double area() const;
  double perimeter() const;
  // Centroid of the enclosed area (the vertex mean for a degenerate polygon).
  double get_centroid_x() const;
  double get_centroid_y() const;

  unsigned int edge_count() const { return size() < 2 ? 0 : size(); }
  // Edge i runs from vertex i to vertex (i+1) mod n.
  void get_edge(unsigned int i, double& x1, double& y1, double& x2, double& y2) const;

 private:
  double signed_area() const;
};
