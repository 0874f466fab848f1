// XYCircle: a centre and radius, posted as VIEW_CIRCLE (e.g. contact alert ranges).
#pragma once

#include <string>

#include "XYObject.h"

class XYCircle : public XYObject {
 public:
  XYCircle() = default;
  XYCircle(double x, double y, double radius) { set(x, y, radius); }

  void set(double x, double y, double radius);
  void set_x(double x) { m_x = x; }
  void set_y(double y) { m_y = y; }
  void set_radius(double r) {
    m_rad = (r < 0) ? 0 : r;
    m_valid = true;
  }
  // Number of vertices a renderer should draw the circle with (drawing hint).
  void set_draw_vertices(unsigned int n) { m_draw_vertices = n; }

  double get_x() const { return m_x; }
  double get_y() const { return m_y; }
  double get_radius() const { return m_rad; }
  unsigned int get_draw_vertices() const { return m_draw_vertices; }
  bool valid() const { return m_valid; }

  bool contains(double x, double y) const;
  // Distance from a point to the circle's edge (0 inside).
  double dist_to(double x, double y) const;
  bool seg_intercepts(double x1, double y1, double x2, double y2) const;

  // "x=1,y=2,radius=3" then the common properties.
  std::string get_spec(int precision = 2) const;

 private:
  double m_x = 0;
  double m_y = 0;
  double m_rad = 0;
  unsigned int m_draw_vertices = 0;
  bool m_valid = false;
};
