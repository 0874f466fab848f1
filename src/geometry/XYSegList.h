// XYSegList: an ordered list of vertices with implied segments between consecutive ones,
// most often a set of waypoints (users guide 71.4).
#pragma once

#include <string>
#include <vector>

#include "XYObject.h"
#include "XYPoint.h"

class XYSegList : public XYObject {
 public:
  void add_vertex(double x, double y, double z = 0);
  void add_vertex(const XYPoint& pt) { add_vertex(pt.x(), pt.y(), pt.z()); }
  // Index out of range leaves the list unchanged and returns false.
  bool alter_vertex(unsigned int i, double x, double y, double z = 0);
  bool delete_vertex(unsigned int i);
  bool insert_vertex(unsigned int i, double x, double y, double z = 0);
  virtual void clear();

  void shift_horz(double d);
  void shift_vert(double d);
  // Rotates by `degs` (clockwise, compass sense) about (cx,cy), or the centre if omitted.
  void rotate(double degs, double cx, double cy);
  void rotate(double degs) { rotate(degs, get_center_x(), get_center_y()); }
  void reverse();
  void apply_snap(double snap);

  unsigned int size() const { return static_cast<unsigned int>(m_vx.size()); }
  bool valid() const { return !m_vx.empty(); }
  double get_vx(unsigned int i) const { return i < m_vx.size() ? m_vx[i] : 0; }
  double get_vy(unsigned int i) const { return i < m_vy.size() ? m_vy[i] : 0; }
  double get_vz(unsigned int i) const { return i < m_vz.size() ? m_vz[i] : 0; }
  XYPoint get_point(unsigned int i) const;

  // Centre of the bounding box.
  double get_center_x() const;
  double get_center_y() const;
  double get_min_x() const;
  double get_max_x() const;
  double get_min_y() const;
  double get_max_y() const;
  // Mean of the vertices.
  double get_avg_x() const;
  double get_avg_y() const;

  // Sum of the segment lengths (open path: last vertex not joined to the first).
  double length() const;
  // Distance from a point to the nearest segment (to the vertex if only one).
  double dist_to_point(double x, double y) const;
  unsigned int closest_vertex(double x, double y) const;
  unsigned int closest_segment(double x, double y) const;
  // True if any segment of this list crosses the given segment.
  bool segs_cross(double x1, double y1, double x2, double y2) const;

  // "pts={x,y[,z]:...}" followed by the common properties; "pts={}" when empty.
  std::string get_spec(int precision = 2) const;
  std::string get_spec_pts(int precision = 2) const;

 protected:
  std::vector<double> m_vx;
  std::vector<double> m_vy;
  std::vector<double> m_vz;
};
