// XYVector: a location with a direction (compass degrees) and magnitude (users guide 71.7),
// e.g. a wind or current sample.
#pragma once

#include <string>

#include "XYObject.h"

class XYVector : public XYObject {
 public:
  XYVector() = default;
  XYVector(double x, double y, double ang, double mag);

  void set_position(double x, double y);
  void set_vector(double ang, double mag);
  // Sets direction and magnitude from the x and y components.
  void set_vector_xy(double xdot, double ydot);
  void set_head_size(double v) { m_head_size = (v < 0) ? 0 : v; }
  // Vector sum with another (ang, mag), keeping the position.
  void augment(double ang, double mag);
  void scale(double factor);

  double x() const { return m_x; }
  double y() const { return m_y; }
  double ang() const { return m_ang; }
  double mag() const { return m_mag; }
  double xdot() const;
  double ydot() const;
  double get_head_size() const { return m_head_size; }  // negative: unset
  bool valid() const { return m_valid; }

  // Always the ang/mag form: "x=5,y=10,ang=45,mag=20".
  std::string get_spec(int precision = 3) const;

 private:
  double m_x = 0;
  double m_y = 0;
  double m_ang = 0;
  double m_mag = 0;
  double m_head_size = -1;
  bool m_valid = false;
};
