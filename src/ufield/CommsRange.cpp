#include "CommsRange.h"

#include <algorithm>

#include "MBUtils.h"

double clampStealth(double stealth) { return std::clamp(stealth, 0.0, 1.0); }
double clampEarange(double earange) { return std::clamp(earange, 1.0, 10.0); }

double effectiveCommsRange(const CommsRangeRule& rule, double stealth_src, double earange_dest) {
  return rule.comms_range * clampStealth(stealth_src) * clampEarange(earange_dest);
}

bool reportReaches(const CommsRangeRule& rule, double range, double stealth_src,
                   double earange_dest, bool same_group_or_groups_off) {
  if (range < rule.critical_range) return true;
  return same_group_or_groups_off && range < effectiveCommsRange(rule, stealth_src, earange_dest);
}

bool messageReaches(const CommsRangeRule& rule, double range, double stealth_src,
                    double earange_dest) {
  return range < effectiveCommsRange(rule, stealth_src, earange_dest);
}

std::optional<std::pair<std::string, double>> parseVehicleFactor(const std::string& spec,
                                                                 const std::string& field) {
  std::string vname;
  std::optional<double> value;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string val = removeWhite(raw);
    const std::string key = tolower(biteString(val, '='));
    double d = 0;
    if (key == "vname")
      vname = val;
    else if (key == field && setDoubleOnString(d, val))
      value = d;
    else
      return std::nullopt;
  }
  if (vname.empty() || !value) return std::nullopt;
  return std::make_pair(toupper(vname), *value);
}

std::optional<double> parseSharedReportsInterval(const std::string& value) {
  const std::string v = tolower(stripBlankEnds(value));
  double interval = 0;
  if (v == "true") return 0.1;
  if (v == "false") return -1.0;
  if (setNonNegDoubleOnString(interval, v)) return interval;
  return std::nullopt;
}
