// One alert of the contact manager (users guide 49.2): an id, the alert and CPA ranges, the
// postings made when a contact comes into alert and goes out of it, and an exclusion
// filter. Configured from the mission file's `alert` lines or BCM_ALERT_REQUEST mail, one or
// several lines per id.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ContactRecord.h"
#include "ExclusionFilter.h"
#include "MissionFlag.h"

struct ContactAlert {
  std::string id;
  double alert_range = -1;  // m; < 0 until given
  double cpa_range = -1;    // m; < 0 until given (then the alert range)
  std::vector<MissionFlag> on_flags;
  std::vector<MissionFlag> off_flags;
  ExclusionFilter filter;
  std::string source;  // "mission file" or the app that asked
  unsigned int requests = 0;

  // An id, an alert range and at least one posting (guide 49.2.1, "Alert Validity").
  bool valid() const { return !id.empty() && alert_range >= 0 && !on_flags.empty(); }
  // Never below the alert range (guide 49.3.1).
  double effectiveCpaRange() const { return cpa_range > alert_range ? cpa_range : alert_range; }
};

// The components of one alert line: "id=K8, on_flag=SAY_MOOS=alarm, off_flag=...,
// alert_range=20, cpa_range=30, match_group=blue, ...". Also read: `onflag`/`offflag`, the
// older `var=V, val="..."` pair (a second on-flag), `range` for alert_range, and
// `alert_range_cpa`/`cpta_range` for cpa_range. Commas inside quotes or braces do not split.
struct AlertLine {
  std::string id;
  std::vector<std::pair<std::string, std::string>> fields;  // in order, keys lower case
};
// nullopt with `error` set when the line has no id.
std::optional<AlertLine> parseAlertLine(const std::string& line, std::string& error);

// Applies a line's fields to an alert with that id; false with `error` naming the first
// field that is unknown or malformed (fields before it are kept).
bool applyAlertLine(ContactAlert& alert, const AlertLine& line, std::string& error);

// The posting of a flag for a contact: $[VNAME], $[X], $[Y], $[LAT], $[LON], $[HDG],
// $[SPD], $[DEP], $[VTYPE], $[UTIME] expanded (also written ${VNAME}).
std::string expandAlertMacros(const std::string& text, const ContactRecord& contact);
