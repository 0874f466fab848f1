#include "HelmSummary.h"

#include "IvPDomainCodec.h"
#include "MBUtils.h"

namespace {

// "name$<UTC entered>$<updates>", and for an active behavior
// "name$<UTC entered>$<pwt>$<pieces>$<cpu>$<updates>$1$$". The cpu is the helm's create time
// so far, the same for every behavior, as the original's. The last three fields are the
// original's; its collision avoidance behaviors fill the two empty ones.
std::string behaviorList(const std::vector<BehaviorStatus>& list, bool active,
                         double total_create_time) {
  std::string out;
  for (const BehaviorStatus& b : list) {
    if (!out.empty()) out += ":";
    out += b.name + "$" + doubleToString(b.entered_utc, 2);
    if (active)
      out += "$" + doubleToString(b.pwt, 5) + "$" + intToString(b.pieces) + "$" +
             doubleToString(total_create_time, 5);
    out += "$" + b.updates;
    if (active) out += "$1$$";
  }
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> HelmSummary::fields(const HelmStatus& s) {
  // An iteration without functions reports no maxima, as the original's does.
  const bool solved = s.ofnum > 0;
  std::vector<std::pair<std::string, std::string>> f = {
      {"iter", uintToString(s.iteration)},
      {"utc_time", doubleToString(s.utc_time, 2)},
      {"ofnum", intToString(s.ofnum)},
      {"total_pcs_formed", intToString(s.pieces_formed)},
      {"total_pcs_cached", intToString(s.pieces_cached)},
      {"warnings", intToString(s.warnings)},
      {"solve_time", doubleToString(s.solve_time, 2)},
      {"create_time", doubleToString(s.create_time, 2)},
      {"max_create_time", doubleToString(solved ? s.max_create_time : 0, 2)},
      {"max_solve_time", doubleToString(solved ? s.max_solve_time : 0, 2)},
      {"max_loop_time", doubleToString(solved ? s.max_loop_time : 0, 2)},
      {"loop_time", doubleToString(s.loop_time, 2)}};
  for (unsigned int i = 0; i < s.domain.size(); ++i) {
    const std::string var = s.domain.getVarName(i);
    std::string value = "varbalk";  // the original's word for "no decision"
    for (const auto& [name, v] : s.decision)
      if (name == var) value = doubleToStringX(v, 5);
    f.emplace_back("var", var + ":" + value);
  }
  std::string modes;
  for (const auto& [var, value] : s.modes) modes += (modes.empty() ? "" : "$") + var + "@" + value;
  f.emplace_back("halted", boolToString(s.halted));
  f.emplace_back("active_goal", boolToString(solved));
  f.emplace_back("modes", modes.empty() ? "none" : modes);
  f.emplace_back("running_bhvs", behaviorList(s.running, false, s.total_create_time));
  f.emplace_back("active_bhvs", behaviorList(s.active, true, s.total_create_time));
  f.emplace_back("disabled_bhvs", behaviorList(s.disabled, false, s.total_create_time));
  f.emplace_back("idle_bhvs", behaviorList(s.idle, false, s.total_create_time));
  f.emplace_back("completed_bhvs", behaviorList(s.completed, false, s.total_create_time));
  f.emplace_back("ivpdomain", "\"" + IvPDomainToString(s.domain) + "\"");
  f.emplace_back("halt_msg", s.halted && !s.halt_msg.empty() ? s.halt_msg : "none");
  return f;
}

std::string HelmSummary::journal(const HelmStatus& status) {
  const auto all = fields(status);
  // A repeated key journals as one group: all of its fields, or none.
  std::map<std::string, std::string> now;
  for (const auto& [key, value] : all) now[key] += value + ",";
  std::string out;
  for (const auto& [key, value] : all) {
    const bool always = key == "iter" || key == "utc_time";
    auto it = m_last.find(key);
    if (!always && it != m_last.end() && it->second == now[key]) continue;
    out += (out.empty() ? "" : ",") + key + "=" + value;
  }
  for (const auto& [key, value] : now) m_last[key] = value;
  return out;
}
