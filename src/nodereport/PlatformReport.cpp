#include "PlatformReport.h"

#include "MBUtils.h"

bool PlatformReport::addInput(const std::string& spec, std::string& why) {
  std::vector<std::string> parts = parseString(spec, ',');
  Input in;
  in.var = stripBlankEnds(parts.empty() ? "" : parts[0]);
  if (in.var.empty() || strContainsWhite(in.var) || in.var.find('=') != std::string::npos) {
    why = "expected <variable>, gap=<secs>, alias=<name>";
    return false;
  }
  for (size_t i = 1; i < parts.size(); ++i) {
    std::string rest = stripBlankEnds(parts[i]);
    const std::string p = tolower(biteStringX(rest, '='));
    if (p == "gap") {
      if (!setNonNegDoubleOnString(in.gap, rest)) return why = "gap must be >= 0", false;
    } else if (p == "alias") {
      in.alias = rest;
    } else {
      why = "unknown component: " + p;
      return false;
    }
  }
  if (in.alias.empty()) in.alias = in.var;
  // A variable given twice (the guide's own example does it) keeps its latest settings.
  for (Input& existing : m_inputs)
    if (existing.var == in.var) {
      existing = in;
      return true;
    }
  m_inputs.push_back(in);
  return true;
}

std::vector<std::string> PlatformReport::variables() const {
  std::vector<std::string> v;
  for (const Input& in : m_inputs) v.push_back(in.var);
  return v;
}

bool PlatformReport::onMail(const std::string& var, const std::string& value) {
  bool any = false;
  for (Input& in : m_inputs)
    if (in.var == var) {
      if (value != in.value || in.last_reported < 0) in.changed = true;
      in.value = value;
      any = true;
    }
  return any;
}

std::optional<std::string> PlatformReport::makeReport(const std::string& platform,
                                                      double utc_time) {
  std::string parts;
  for (Input& in : m_inputs) {
    if (!in.changed) continue;
    if (in.last_reported >= 0 && utc_time - in.last_reported < in.gap) continue;
    parts += "," + in.alias + "=" + in.value;
    in.changed = false;
    in.last_reported = utc_time;
  }
  if (parts.empty()) return std::nullopt;
  return "platform=" + platform + ",utc_time=" + doubleToString(utc_time, 2) + parts;
}
