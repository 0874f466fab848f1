// A uSimMarineV22 wormhole (users guide 54.9): a vehicle entering the madrid polygon
// reappears at the same offset from the weber polygon's centre. Only the from_madrid
// direction exists, as in the original.
#pragma once

#include <string>

#include "XYPolygon.h"

class Wormhole {
 public:
  explicit Wormhole(std::string tag = "") : m_tag(std::move(tag)) {}

  // One component of a `wormhole = tag=..., ...` line (tag handled by the caller):
  // madrid_poly, weber_poly, connection, id_change, delay. False with `why` on a bad value.
  bool setParam(const std::string& param, const std::string& value, std::string& why);

  const std::string& tag() const { return m_tag; }
  bool ready() const { return m_madrid.size() >= 3 && m_weber.size() >= 3; }

  // If (x,y) just entered the madrid polygon (it was outside on the previous call), moves it
  // to weber and returns true.
  bool apply(double& x, double& y);

 private:
  std::string m_tag;
  XYPolygon m_madrid;
  XYPolygon m_weber;
  bool m_was_inside = false;
};
