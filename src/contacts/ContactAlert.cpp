#include "ContactAlert.h"

#include <algorithm>

#include "MBUtils.h"
#include "MacroExpander.h"

std::optional<AlertLine> parseAlertLine(const std::string& line, std::string& error) {
  AlertLine out;
  for (const auto& part : parseStringQ(line, ',')) {
    std::string value = part;
    const std::string key = tolower(stripBlankEnds(biteStringX(value, '=')));
    if (key.empty() && stripBlankEnds(value).empty()) continue;
    if (key == "id") {
      out.id = stripBlankEnds(value);
      continue;
    }
    out.fields.emplace_back(key, stripBlankEnds(value));
  }
  if (out.id.empty()) {
    error = "alert without an id: " + line;
    return std::nullopt;
  }
  return out;
}

namespace {

bool addFlag(std::vector<MissionFlag>& flags, const std::string& text) {
  auto flag = MissionFlag::parse(text);
  if (!flag) return false;
  // A request repeated (the helm restarted, an alert re-sent) must not post twice.
  const bool known = std::any_of(flags.begin(), flags.end(), [&](const MissionFlag& f) {
    return f.var == flag->var && f.value == flag->value;
  });
  if (!known) flags.push_back(*flag);
  return true;
}

bool setRange(double& target, const std::string& value) {
  double v = 0;
  if (!setNonNegDoubleOnString(v, value)) return false;
  target = v;
  return true;
}

}  // namespace

bool applyAlertLine(ContactAlert& alert, const AlertLine& line, std::string& error) {
  alert.id = line.id;
  std::string pending_var;
  for (const auto& [key, value] : line.fields) {
    bool ok = true;
    if (key == "on_flag" || key == "onflag") {
      ok = addFlag(alert.on_flags, value);
    } else if (key == "off_flag" || key == "offflag") {
      ok = addFlag(alert.off_flags, value);
    } else if (key == "var") {
      ok = !value.empty() && !strContainsWhite(value);
      pending_var = value;
    } else if (key == "val") {
      ok = !pending_var.empty() && addFlag(alert.on_flags, pending_var + "=" + value);
      pending_var.clear();
    } else if (key == "alert_range" || key == "range") {
      ok = setRange(alert.alert_range, value);
    } else if (key == "cpa_range" || key == "alert_range_cpa" || key == "cpta_range") {
      ok = setRange(alert.cpa_range, value);
    } else if (ExclusionFilter::isFilterParam(key)) {
      ok = alert.filter.setParam(key, value);
    } else {
      ok = false;
    }
    if (!ok) {
      error = "alert " + line.id + ": bad or unknown field " + key + "=" + value;
      return false;
    }
  }
  if (!pending_var.empty()) {
    error = "alert " + line.id + ": var=" + pending_var + " without a val";
    return false;
  }
  return true;
}

std::string expandAlertMacros(const std::string& text, const ContactRecord& c) {
  return expandMacros(text, [&c](const std::string& name) -> std::optional<std::string> {
    if (name == "VNAME") return c.name;
    if (name == "X") return doubleToStringX(c.x, 2);
    if (name == "Y") return doubleToStringX(c.y, 2);
    if (name == "LAT") return c.lat ? std::optional(doubleToStringX(*c.lat, 8)) : std::nullopt;
    if (name == "LON") return c.lon ? std::optional(doubleToStringX(*c.lon, 8)) : std::nullopt;
    if (name == "HDG") return doubleToStringX(c.heading, 2);
    if (name == "SPD") return doubleToStringX(c.speed, 2);
    if (name == "DEP") return doubleToStringX(c.depth, 2);
    if (name == "VTYPE") return c.type;
    if (name == "UTIME") return doubleToStringX(c.utc, 2);
    return std::nullopt;
  });
}
