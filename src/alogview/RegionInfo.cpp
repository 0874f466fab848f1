#include "RegionInfo.h"

#include "MBUtils.h"

RegionInfo parseRegionInfo(const std::string& value) {
  RegionInfo r;
  for (const std::string& part : parseString(value, ',')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = tolower(stripBlankEnds(part.substr(0, eq)));
    const std::string val = stripBlankEnds(part.substr(eq + 1));
    double d = 0;
    const bool num = setDoubleOnString(d, val);
    if (key == "lat_datum" && num) r.lat_datum = d;
    if (key == "lon_datum" && num) r.lon_datum = d;
    if (key == "zoom" && num) r.zoom = d;
    if (key == "pan_x" && num) r.pan_x = d;
    if (key == "pan_y" && num) r.pan_y = d;
    if (key == "img_file") r.img_file = val;
  }
  return r;
}
