// REGION_INFO, as pMarineViewer posts it (guide 88.5) and a log keeps it:
//   lat_datum=42.358436, lon_datum=-71.087448, img_file=MIT_SP.tif, zoom=2.5, pan_x=129, pan_y=-364
// alogview takes the datum, the background image and the view hints from it.
#pragma once

#include <optional>
#include <string>

struct RegionInfo {
  std::optional<double> lat_datum, lon_datum;
  std::string img_file;
  std::optional<double> zoom, pan_x, pan_y;
};

RegionInfo parseRegionInfo(const std::string& value);
