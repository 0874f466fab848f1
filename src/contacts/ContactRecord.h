// One contact as its latest node report describes it (users guide ch. 15, 49): what the
// contact manager, the collision detector and the contact behaviors know about a vehicle
// other than ownship.
#pragma once

#include <optional>
#include <string>

#include "MotionState.h"

class CMOOSGeodesy;

struct ContactRecord {
  std::string name;
  std::string type;   // "" when the report has no TYPE
  std::string group;  // "" when the report has no GROUP
  double x = 0;
  double y = 0;
  double heading = 0;
  double speed = 0;
  double depth = 0;
  std::optional<double> lat, lon;
  double utc = 0;  // the report's TIME (UTC seconds), 0 when it has none
  double length = 0;

  MotionState motion() const { return {x, y, heading, speed}; }
};

// How local coordinates are taken from a report that also carries latitude and longitude
// (pContactMgrV20's contact_local_coords, guide 49.9).
enum class CoordPolicy {
  Verbatim,     // X and Y as reported
  LazyLatLon,   // X and Y from LAT/LON when the report has no X or Y
  ForceLatLon,  // always from LAT/LON when the report has them
};
// "verbatim", "lazy_lat_lon", "force_lat_lon" (any case); nullopt for anything else.
std::optional<CoordPolicy> coordPolicyFromString(const std::string& text);

// A node report (either serialization of NodeRecord) as a contact. Nothing when it cannot be
// read, has no NAME, or gives no position under the policy (`geodesy` converts LAT/LON and
// may be null for Verbatim).
std::optional<ContactRecord> contactFromReport(const std::string& report,
                                               CoordPolicy policy = CoordPolicy::Verbatim,
                                               const CMOOSGeodesy* geodesy = nullptr);
