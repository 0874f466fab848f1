// The range rules of uFldNodeComms (users guide 95.2-95.4), as pure functions.
//
// A report or message goes from src to dest if
//   range < comms_range * stealth(src) * earange(dest)                        (eq. 15)
// Node reports are also shared within the critical range, whatever the groups (eq. 13):
//   range < critical_range
// and, when groups apply, only between vehicles of one group outside it.
#pragma once

#include <optional>
#include <string>
#include <utility>

struct CommsRangeRule {
  double comms_range = 100;
  double critical_range = 30;
};

// Stealth is clamped to [0, 1] and earange to [1, 10] (the parameter listing's ranges).
double clampStealth(double stealth);
double clampEarange(double earange);

double effectiveCommsRange(const CommsRangeRule& rule, double stealth_src, double earange_dest);

bool reportReaches(const CommsRangeRule& rule, double range, double stealth_src,
                   double earange_dest, bool same_group_or_groups_off);
bool messageReaches(const CommsRangeRule& rule, double range, double stealth_src,
                    double earange_dest);

// "vname=alpha, stealth=0.75" (field "stealth") or "vname=alpha, earange=1.5": the upper-case
// vehicle name and the factor, unclamped; nothing if malformed.
std::optional<std::pair<std::string, double>> parseVehicleFactor(const std::string& spec,
                                                                 const std::string& field);

// shared_node_reports / UNC_SHARED_NODE_REPORTS: true (every 0.1 real s), false (-1: off) or
// an interval in real seconds; nothing if it is none of these.
std::optional<double> parseSharedReportsInterval(const std::string& value);
