#include "ContactRecord.h"

#include "MBUtils.h"
#include "MOOSGeodesy.h"
#include "NodeRecord.h"

std::optional<CoordPolicy> coordPolicyFromString(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "verbatim") return CoordPolicy::Verbatim;
  if (t == "lazy_lat_lon") return CoordPolicy::LazyLatLon;
  if (t == "force_lat_lon") return CoordPolicy::ForceLatLon;
  return std::nullopt;
}

std::optional<ContactRecord> contactFromReport(const std::string& report, CoordPolicy policy,
                                               const CMOOSGeodesy* geodesy) {
  const std::optional<NodeRecord> node = stringToNodeRecord(report);
  if (!node || node->name.empty()) return std::nullopt;
  ContactRecord c;
  c.name = node->name;
  c.type = node->type;
  c.group = node->group;
  c.lat = node->lat;
  c.lon = node->lon;
  c.heading = node->heading.value_or(0);
  c.speed = node->speed.value_or(0);
  c.depth = node->depth.value_or(0);
  c.utc = node->time.value_or(0);
  c.length = node->length.value_or(0);

  const bool have_xy = node->x && node->y;
  const bool have_geo = node->lat && node->lon && geodesy && geodesy->IsInitialised();
  const bool from_geo = have_geo && (policy == CoordPolicy::ForceLatLon ||
                                     (policy == CoordPolicy::LazyLatLon && !have_xy));
  if (from_geo) {
    double north = 0, east = 0;
    if (!geodesy->LatLong2LocalUTM(*node->lat, *node->lon, north, east)) return std::nullopt;
    c.x = east;
    c.y = north;
  } else if (have_xy) {
    c.x = *node->x;
    c.y = *node->y;
  } else {
    return std::nullopt;
  }
  return c;
}
