// The parts of a viewer page's messages that come from the scene model alone, for any app
// serving the viewer page (src/web/assets/viewer.js): the vehicle outlines the page draws
// bodies with, the settings its menus and background drawing read, and what its status line
// and tests read of the vehicles.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "Scene.h"
#include "SceneSettings.h"

// {"kayak":[x0,y0,x1,y1,...],...}: every outline of VehicleShapes, in body units.
std::string vehicleOutlinesJson();
// {"hash_viewable":true,...,"datum_color_hex":"#ff0000"}: the settings the page uses, then
// `more` as strings (an app's own settings the page shows, pMarineViewer's refresh_mode).
std::string pageSettingsJson(const SceneSettings& s,
                             const std::vector<std::pair<std::string, std::string>>& more = {});
// {"name":..,"type":..,"x":..,"y":..,"lat":..,"lon":..,"spd":..,"hdg":..,"dep":..,"age":..}
// of the active vehicle (lat/lon when its reports give them; age: seconds since its last
// report at `now`), or null when there is none.
std::string activeVehicleJson(const Scene& scene, double now);
// {"abe":{"x":..,"y":..},...}: where each vehicle is.
std::string vehiclePositionsJson(const Scene& scene);
