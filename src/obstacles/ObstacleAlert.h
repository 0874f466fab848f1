// An obstacle alert configuration (users guide 58.3.3): where alerts go and within what
// range. The helm's AvoidObstacle template asks for one with OBM_ALERT_REQUEST
// ("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=15"); pObstacleMgr's general_alert
// lines add standing ones. Each alert names the behavior to spawn or update:
// "name=avd_ob_ob_3#poly=pts={...},label=ob_3#id=ob_3".
#pragma once

#include <optional>
#include <string>

#include "XYPolygon.h"

struct ObstacleAlert {
  std::string name;  // prefix of the spawned behaviors' names
  std::string update_var;
  double alert_range = 20;

  // The alert text for one obstacle, in the original's form.
  std::string alertFor(const XYPolygon& poly, int precision = 2) const;
};

// "name=..,update_var=..,alert_range=.." in any order; `default_name` when no name is
// given. Nothing without an update_var, or with a bad or negative range.
std::optional<ObstacleAlert> parseObstacleAlert(const std::string& text,
                                                const std::string& default_name,
                                                double default_range);
