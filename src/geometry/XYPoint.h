// XYPoint: a point in the x-y plane with an optional z (users guide 71.3).
#pragma once

#include <string>

#include "XYObject.h"

class XYPoint : public XYObject {
 public:
  XYPoint() = default;
  XYPoint(double x, double y, double z = 0) : m_x(x), m_y(y), m_z(z), m_valid(true) {}

  void set_vertex(double x, double y, double z = 0);
  void set_vx(double x) {
    m_x = x;
    m_valid = true;
  }
  void set_vy(double y) {
    m_y = y;
    m_valid = true;
  }
  void set_vz(double z) { m_z = z; }
  void shift_x(double d) { m_x += d; }
  void shift_y(double d) { m_y += d; }
  void apply_snap(double snap);
  void clear();

  double x() const { return m_x; }
  double y() const { return m_y; }
  double z() const { return m_z; }
  double get_vx() const { return m_x; }
  double get_vy() const { return m_y; }
  double get_vz() const { return m_z; }
  // A default-constructed point is invalid until a position is given; parsers return one
  // on bad input.
  bool valid() const { return m_valid; }

  // The one serialization format: "x=60,y=-40[,z=12]" then the common properties.
  std::string get_spec(int precision = 2) const;
  // The same with extra "param=value,..." pairs applied to a copy first (guide Listing
  // 13.4: get_spec("active=false")); pairs that are not common properties are appended.
  std::string get_spec(const std::string& params) const;
  std::string get_spec(const char* params) const { return get_spec(std::string(params)); }

 private:
  double m_x = 0;
  double m_y = 0;
  double m_z = 0;
  bool m_valid = false;
};
