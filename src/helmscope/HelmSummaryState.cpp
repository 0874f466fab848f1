#include "HelmSummaryState.h"

#include "MBUtils.h"

const std::vector<std::string>& HelmSummaryState::groups() {
  static const std::vector<std::string> g = {"active", "running", "idle", "disabled", "completed"};
  return g;
}

void HelmSummaryState::apply(const std::string& summary) {
  std::vector<std::pair<std::string, std::string>> vars;
  // Values may hold commas inside quotes (ivpdomain="speed,0,4,41:course,0,359,360").
  for (const std::string& part : parseStringQ(summary, ',')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = stripBlankEnds(part.substr(0, eq));
    const std::string value = stripBlankEnds(part.substr(eq + 1));
    if (key == "var") {
      const size_t colon = value.rfind(':');
      if (colon != std::string::npos)
        vars.emplace_back(value.substr(0, colon), value.substr(colon + 1));
      continue;
    }
    fields_[key] = value;
  }
  if (!vars.empty()) decision_ = std::move(vars);
}

void HelmSummaryState::clear() {
  fields_.clear();
  decision_.clear();
}

std::string HelmSummaryState::field(const std::string& key) const {
  auto it = fields_.find(key);
  return it == fields_.end() ? "" : it->second;
}

double HelmSummaryState::number(const std::string& key, double fallback) const {
  double d = 0;
  return setDoubleOnString(d, field(key)) ? d : fallback;
}

std::vector<SummaryBehavior> HelmSummaryState::behaviors(const std::string& group) const {
  std::vector<SummaryBehavior> out;
  const std::string list = field(group + "_bhvs");
  if (list.empty() || list == "none") return out;
  const bool active = group == "active";
  for (const std::string& entry : parseString(list, ':')) {
    const std::vector<std::string> f = parseString(entry, '$');
    if (f.empty() || f[0].empty()) continue;
    SummaryBehavior b;
    b.name = f[0];
    if (f.size() > 1) setDoubleOnString(b.since, f[1]);
    if (active) {
      if (f.size() > 2) b.pwt = f[2];
      if (f.size() > 3) b.pieces = f[3];
      if (f.size() > 4) b.cpu = f[4];
      if (f.size() > 5) b.updates = f[5];
    } else if (f.size() > 2) {
      b.updates = f[2];
    }
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<std::string> HelmSummaryState::modes() const {
  const std::string m = field("modes");
  if (m.empty() || m == "none") return {};
  return parseString(m, '$');
}

std::string domainText(const std::string& domain) {
  std::string d = stripBlankEnds(domain);
  if (d.size() >= 2 && d.front() == '"' && d.back() == '"') d = d.substr(1, d.size() - 2);
  std::string out;
  for (const std::string& var : parseString(d, ':')) {
    if (stripBlankEnds(var).empty()) continue;
    out += (out.empty() ? "[" : " [") + stripBlankEnds(var) + "]";
  }
  return out;
}
