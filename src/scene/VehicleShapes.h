// The outline drawn for each vehicle type of a node report (users guide 46.9.3): kayak,
// uuv/auv, glider, mokai, ship, longship, heron, wamv, buoy (a circle), swimmer (a triangle),
// cray/crayx/bcray/bcrayx; any other type is drawn as a ship, as in the original. Outlines
// are in body units: the vehicle is 1 long, the bow points to +y, (0,0) is its centre.
#pragma once

#include <string>
#include <utility>
#include <vector>

using Outline = std::vector<std::pair<double, double>>;

// The canonical shape name for a TYPE ("AUV" -> "uuv", "tanker" -> "ship").
std::string vehicleShapeName(const std::string& type);
const Outline& vehicleOutline(const std::string& shape_name);
// Every shape name, for the page's table of outlines.
const std::vector<std::string>& vehicleShapeNames();
