// XYSeglr: a list of segments followed by a ray from the last vertex (users guide 71.6),
// used to show an intended manoeuvre.
#pragma once

#include <string>

#include "XYObject.h"
#include "XYSegList.h"

class XYSeglr : public XYObject {
 public:
  XYSeglr() = default;
  explicit XYSeglr(double ray_angle) : m_ray_angle(ray_angle) {}

  void add_vertex(double x, double y) { m_seglist.add_vertex(x, y); }
  void set_seglist(const XYSegList& s) { m_seglist = s; }
  void set_ray_angle(double ang);
  void set_ray_len(double v) { m_ray_len = (v < 0) ? 0 : v; }
  void set_head_size(double v) { m_head_size = (v < 0) ? 0 : v; }
  void clear();

  const XYSegList& get_seglist() const { return m_seglist; }
  unsigned int size() const { return m_seglist.size(); }
  double get_vx(unsigned int i) const { return m_seglist.get_vx(i); }
  double get_vy(unsigned int i) const { return m_seglist.get_vy(i); }
  double get_ray_angle() const { return m_ray_angle; }
  double get_ray_len() const { return m_ray_len; }
  double get_head_size() const { return m_head_size; }
  bool valid() const { return m_seglist.size() > 0; }
  // End of the drawn ray (ray_len metres from the last vertex).
  double get_ray_base_x() const;
  double get_ray_base_y() const;

  // "pts={5,5:30,10:90,-20},ray=45" then ray_len/head_size when not default, then the
  // common properties.
  std::string get_spec(int precision = 2) const;

 private:
  XYSegList m_seglist;
  double m_ray_angle = 0;
  double m_ray_len = 10;   // metres, guide default
  double m_head_size = 3;  // metres, guide default
};
