// The parts of a viewer page's messages that come from the scene model alone, for any app
// serving the viewer page (src/web/assets/viewer.js): the vehicle outlines the page draws
// bodies with, and the settings its menus and background drawing read.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "SceneSettings.h"

// {"kayak":[x0,y0,x1,y1,...],...}: every outline of VehicleShapes, in body units.
std::string vehicleOutlinesJson();
// {"hash_viewable":true,...,"datum_color_hex":"#ff0000"}: the settings the page uses, then
// `more` as strings (an app's own settings the page shows, pMarineViewer's refresh_mode).
std::string pageSettingsJson(const SceneSettings& s,
                             const std::vector<std::pair<std::string, std::string>>& more = {});
