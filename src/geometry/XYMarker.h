// XYMarker: a typed symbol (buoy, sensor, hazard...) at a local or earth position, posted as
// VIEW_MARKER (users guide 46.8.4).
#pragma once

#include <string>

#include "XYObject.h"

class XYMarker : public XYObject {
 public:
  void set_vx(double x) {
    m_x = x;
    m_xy_set = true;
  }
  void set_vy(double y) {
    m_y = y;
    m_xy_set = true;
  }
  void set_lat(double lat) {
    m_lat = lat;
    m_latlon_set = true;
  }
  void set_lon(double lon) {
    m_lon = lon;
    m_latlon_set = true;
  }
  void set_width(double w) { m_width = (w < 0) ? 0 : w; }
  void set_scale(double s) { m_scale = (s < 0) ? 0 : s; }
  void set_color(const std::string& c) { m_color = c; }
  void set_secondary_color(const std::string& c) { m_secondary_color = c; }

  double get_vx() const { return m_x; }
  double get_vy() const { return m_y; }
  double get_lat() const { return m_lat; }
  double get_lon() const { return m_lon; }
  // When both are given, the earth position takes precedence (guide 46.8.4).
  bool has_latlon() const { return m_latlon_set; }
  bool has_xy() const { return m_xy_set; }
  double get_width() const { return m_width; }
  double get_scale() const { return m_scale; }
  const std::string& get_color() const { return m_color; }
  const std::string& get_secondary_color() const { return m_secondary_color; }
  // Needs a marker type and a position.
  bool valid() const { return !m_type.empty() && (m_xy_set || m_latlon_set); }

  std::string get_spec(int precision = 2) const;

 private:
  double m_x = 0;
  double m_y = 0;
  double m_lat = 0;
  double m_lon = 0;
  bool m_xy_set = false;
  bool m_latlon_set = false;
  double m_width = 10;  // metres; shapes are about 10x10 m by default
  double m_scale = 1;
  std::string m_color;
  std::string m_secondary_color;
};
