// One obstacle as the obstacle apps pass it around (users guide 58.2.1, 61.7.1):
// "pts={x,y:...},label=ob_4,duration=5". uFldObstacleSim posts it to GIVEN_OBSTACLE and
// KNOWN_OBSTACLE, pObstacleMgr reads it from GIVEN_OBSTACLE and its given_obstacle lines,
// uFldCollObDetect from KNOWN_OBSTACLE, and obstacle files hold it after "poly =".
#pragma once

#include <optional>
#include <string>

#include "XYPolygon.h"

struct ObstacleSpec {
  XYPolygon poly;        // convex; carries the label (poly.get_label())
  double duration = -1;  // seconds the obstacle lasts without a refresh, -1 = forever

  const std::string& label() const { return poly.get_label(); }
  // "pts={..},label=..[,duration=..]" with vertices at `precision` decimals (trailing zeros
  // dropped) and the duration at two, as the original posts them.
  std::string spec(int precision = 2) const;
};

// Reads the form above; `id=` is accepted for `label=` and other polygon properties
// (colors...) are kept. Nothing when the vertices are missing or not a convex polygon, or the
// duration is not a number.
std::optional<ObstacleSpec> parseObstacleSpec(const std::string& text);
