#include "IvPBehavior.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "MBUtils.h"

std::string behaviorStateName(BehaviorState state) {
  switch (state) {
    case BehaviorState::Unset:
      return "unset";
    case BehaviorState::Idle:
      return "idle";
    case BehaviorState::Running:
      return "running";
    case BehaviorState::Active:
      return "active";
    case BehaviorState::Complete:
      return "complete";
  }
  return "unset";
}

IvPBehavior::IvPBehavior(IvPDomain domain) : m_domain(domain), m_helm_domain(std::move(domain)) {}

bool IvPBehavior::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == "name") {
    if (value.empty() || strContainsWhite(value)) return false;
    m_descriptor = value;
    return true;
  }
  if (param == "priority" || param == "pwt") {
    double pwt = 0;
    if (!setNonNegDoubleOnString(pwt, value) || !std::isfinite(pwt)) return false;
    m_priority_wt = pwt;
    return true;
  }
  if (param == "condition") {
    auto parsed = LogicCondition::parse(value);
    if (!parsed.ok()) {
      m_param_error = "bad condition: " + parsed.error.describe();
      return false;
    }
    m_conditions.push_back(*parsed.condition);
    return true;
  }
  if (param == "runflag" || param == "idleflag" || param == "activeflag" ||
      param == "inactiveflag" || param == "endflag" || param == "spawnflag" ||
      param == "configflag")
    return setFlag(param + "s", value);
  if (param == "updates") return setNonWhiteVarOnString(m_update_var, value);
  if (param == "duration") {
    const std::string v = tolower(value);
    if (v == "unlimited" || v == "no-time-limit") {
      m_duration = -1;
      return true;
    }
    return setNonNegDoubleOnString(m_duration, value);
  }
  if (param == "duration_idle_decay") return setBooleanOnString(m_duration_idle_decay, value);
  if (param == "duration_status") return setNonWhiteVarOnString(m_duration_status_var, value);
  if (param == "duration_reset") {
    m_duration_reset = VarDataPair::parseFlag(value);
    return m_duration_reset.has_value();
  }
  if (param == "perpetual") return setBooleanOnString(m_perpetual, value);
  if (param == "post_mapping") {
    std::string rest = value;
    const std::string from = biteStringX(rest, ',');
    if (from.empty() || rest.empty() || strContainsWhite(from) || strContainsWhite(rest))
      return false;
    m_post_mapping[from] = rest;
    return true;
  }
  if (param == "nostarve" || param == "no_starve") {
    auto parts = parseString(value, ',');
    if (parts.size() < 2) return false;
    double secs = 0;
    if (!setPosDoubleOnString(secs, parts.back())) return false;
    parts.pop_back();
    std::vector<std::string> vars;
    for (auto& p : parts) {
      p = stripBlankEnds(p);
      if (p.empty() || strContainsWhite(p)) return false;
      vars.push_back(p);
    }
    m_nostarve_vars = vars;
    m_nostarve_secs = secs;
    return true;
  }
  if (param == "templating") {
    const std::string v = tolower(value);
    if (v != "disallowed" && v != "clone" && v != "spawn") return false;
    m_templating = v;
    return true;
  }
  return false;
}

bool IvPBehavior::setFlag(const std::string& type, const std::string& value) {
  auto pair = VarDataPair::parseFlag(value);
  if (!pair) return false;
  pair->key = "repeatable";  // flags mark transitions; filtering them would lose repeats
  m_flags[type].push_back(*pair);
  return true;
}

bool IvPBehavior::applyParam(const std::string& param, const std::string& value) {
  m_param_error.clear();
  if (IvPBehavior::setParam(param, value)) return true;
  if (!m_param_error.empty()) return false;
  return setParam(param, value);
}

void IvPBehavior::checkUpdates() {
  if (m_update_var.empty() || !m_info_buffer) return;
  bool ok = false;
  const auto updates = m_info_buffer->sQueryDeltas(m_update_var, ok);
  bool changed = false;
  for (const auto& update : updates) {
    if (!m_ignore_update.empty() && update == m_ignore_update) continue;
    std::vector<std::pair<std::string, std::string>> pairs;
    bool for_us = true;
    for (const auto& part : parseString(update, '#')) {
      std::string value = part;
      const std::string param = biteStringX(value, '=');
      if (param.empty()) continue;
      if (tolower(param) == "name") {
        for_us = value == m_descriptor ||
                 (!m_template_name.empty() && m_template_name + value == m_descriptor);
        continue;
      }
      pairs.emplace_back(param, value);
    }
    if (!for_us) continue;
    std::string bad;
    for (const auto& [param, value] : pairs) {
      if (applyParam(param, value)) continue;
      if (!bad.empty()) bad += ", ";
      bad += param;
    }
    if (bad.empty()) {
      ++m_good_updates;
    } else {
      ++m_bad_updates;
      postWMessage("Faulty update for behavior: " + toupper(m_descriptor) +
                   ". Bad parameter(s): " + bad + ".");
    }
    changed = true;
  }
  m_ignore_update.clear();
  if (changed) onSetParamComplete();
}

bool IvPBehavior::isRunnable() {
  const double now = getBufferCurrTime();
  if (durationTimedOut(now)) return false;
  if (!m_nostarve_vars.empty()) {
    for (const auto& var : m_nostarve_vars) {
      const double age = getBufferTimeVal(var);
      if (age < 0 || age > m_nostarve_secs) {
        postEMessage(var + " is stale (nostarve " + doubleToStringX(m_nostarve_secs) + " s)");
        return false;
      }
    }
  }
  if (m_info_buffer) {
    for (const auto& condition : m_conditions)
      if (!condition.evaluate(*m_info_buffer)) return false;
  }
  if (!domainUsable()) {
    postEMessage("behavior domain is empty or not part of the helm domain");
    return false;
  }
  if (!m_duration_started) {
    m_duration_started = true;
    m_duration_elapsed = 0;
    m_duration_last_time = now;
  }
  postDurationStatus(now);
  return true;
}

bool IvPBehavior::durationTimedOut(double now) {
  if (m_duration_started) {
    const bool was_running = m_state == BehaviorState::Running || m_state == BehaviorState::Active;
    if (m_duration_idle_decay || was_running) m_duration_elapsed += now - m_duration_last_time;
    m_duration_last_time = now;
  }
  // A reset noted this iteration restores the full duration.
  if (m_duration_reset && m_info_buffer) {
    bool ok = false;
    const VarDataPair& reset = *m_duration_reset;
    if (reset.is_string) {
      for (const auto& v : m_info_buffer->sQueryDeltas(reset.var, ok))
        if (MOOSStrCmp(v, reset.sval)) m_duration_elapsed = 0;
    } else {
      for (double v : m_info_buffer->dQueryDeltas(reset.var, ok))
        if (v == reset.dval) m_duration_elapsed = 0;
    }
  }
  if (!m_duration_started) return false;
  if (m_duration < 0 || m_duration_elapsed < m_duration) return false;
  m_duration_started = false;
  m_duration_elapsed = 0;
  setComplete();
  return true;
}

void IvPBehavior::postDurationStatus(double now) {
  if (m_duration_status_var.empty() || m_duration < 0) return;
  const double remaining = std::max(0.0, m_duration - m_duration_elapsed);
  // Whole seconds while plenty remain keep the duplication filter effective.
  const double shown = remaining >= 10 ? std::round(remaining) : std::round(remaining * 100) / 100;
  postMessage(m_duration_status_var, shown);
}

bool IvPBehavior::domainUsable() const {
  // The solver needs each variable exactly as the helm declares it (fact: depth:0:500:101
  // fits a helm domain depth:0:500:101, depth:0:100:101 does not).
  if (m_domain.size() == 0) return false;
  for (unsigned int i = 0; i < m_domain.size(); ++i) {
    const int j = m_helm_domain.getIndex(m_domain.getVarName(i));
    if (j < 0 || !m_domain.sameVar(i, m_helm_domain, static_cast<unsigned int>(j))) return false;
  }
  return true;
}

void IvPBehavior::postFlags(const std::string& flag_type) {
  auto it = m_flags.find(flag_type);
  if (it != m_flags.end()) postFlagList(it->second);
}

void IvPBehavior::postFlagList(const std::vector<VarDataPair>& flags) {
  for (size_t i = 0; i < flags.size(); ++i) {
    // Of several flags on one variable only the last is posted, as the original does
    // (alpha.bhv's three INFO activeflags post INFO = BHV_Waypoint alone).
    bool overridden = false;
    for (size_t j = i + 1; j < flags.size() && !overridden; ++j)
      overridden = flags[j].var == flags[i].var;
    if (overridden) continue;
    VarDataPair flag = flags[i];
    if (flag.is_string) {
      const std::string expanded = expandMacros(flag.sval);
      // A value that is a number once expanded goes out as one (CRUISE_SPD = $[SPEED]
      // arrives as the double 3 in the original's logs).
      if (expanded != flag.sval && isNumber(expanded, false))
        flag = VarDataPair::make(flag.var, std::strtod(expanded.c_str(), nullptr), flag.key);
      else
        flag.sval = expanded;
    }
    addMessage(flag);
  }
}

std::string IvPBehavior::expandMacros(std::string text) const {
  if (text.find("$[") == std::string::npos) return text;
  text = findReplace(text, "$[OWNSHIP]", m_us_name);
  text = findReplace(text, "$[BHVNAME]", m_descriptor);
  text = findReplace(text, "$[BHVTYPE]", m_behavior_type);
  // Three decimals, as the original's (SUMMARY=speed=3,time=368.361 in its Alpha log).
  return findReplace(text, "$[DUR_RUN_TIME]", doubleToStringX(m_duration_elapsed, 3));
}

void IvPBehavior::setComplete() {
  postFlags("endflags");
  if (m_perpetual) {
    m_duration_started = false;
    m_duration_elapsed = 0;
    return;
  }
  if (m_completed) return;
  m_completed = true;
  onCompleteState();
}

void IvPBehavior::setRunState(BehaviorState state, double time) {
  if (state != m_state) m_state_time = time;
  m_state = state;
}

std::vector<VarDataPair> IvPBehavior::takeMessages() {
  std::vector<VarDataPair> out;
  out.swap(m_messages);
  return out;
}

std::vector<std::string> IvPBehavior::getInfoVars() const {
  std::vector<std::string> names = m_info_vars;
  for (const auto& c : m_conditions)
    for (const auto& v : c.getVarNames()) addUnique(names, v);
  addUnique(names, m_update_var);
  for (const auto& v : m_nostarve_vars) addUnique(names, v);
  if (m_duration_reset) addUnique(names, m_duration_reset->var);
  return names;
}

std::vector<std::string> IvPBehavior::getStateVars() const {
  std::vector<std::string> names;
  for (const auto& c : m_conditions)
    for (const auto& v : c.getVarNames()) addUnique(names, v);
  for (const char* type : {"runflags", "idleflags", "activeflags", "inactiveflags", "endflags"}) {
    auto it = m_flags.find(type);
    if (it == m_flags.end()) continue;
    for (const auto& flag : it->second) addUnique(names, flag.var);
  }
  return names;
}

void IvPBehavior::addInfoVars(std::string var_names, std::string type) {
  for (const auto& name : parseString(var_names, ',')) addUnique(m_info_vars, stripBlankEnds(name));
}

std::string IvPBehavior::getBufferStringVal(std::string var, bool& ok) const {
  ok = false;
  return m_info_buffer ? m_info_buffer->sQuery(var, ok) : std::string();
}

double IvPBehavior::getBufferDoubleVal(std::string var, bool& ok) const {
  ok = false;
  return m_info_buffer ? m_info_buffer->dQuery(var, ok) : 0.0;
}

double IvPBehavior::getBufferTimeVal(std::string var) const {
  return m_info_buffer ? m_info_buffer->tQuery(var) : -1;
}

double IvPBehavior::getBufferCurrTime() const {
  return m_info_buffer ? m_info_buffer->getCurrTime() : 0;
}

std::vector<std::string> IvPBehavior::getBufferStringVector(std::string var, bool& ok) const {
  ok = false;
  return m_info_buffer ? m_info_buffer->sQueryDeltas(var, ok) : std::vector<std::string>();
}

std::vector<double> IvPBehavior::getBufferDoubleVector(std::string var, bool& ok) const {
  ok = false;
  return m_info_buffer ? m_info_buffer->dQueryDeltas(var, ok) : std::vector<double>();
}

void IvPBehavior::addMessage(VarDataPair pair) {
  // One mapping step only: post_mapping is deliberately not transitive (guide §7.2.8).
  auto it = m_post_mapping.find(pair.var);
  if (it != m_post_mapping.end()) {
    if (it->second == "SILENT") return;
    pair.var = it->second;
  }
  m_messages.push_back(std::move(pair));
}

void IvPBehavior::postMessage(std::string var, std::string value, std::string key) {
  addMessage(VarDataPair::make(var, value, key));
}

void IvPBehavior::postMessage(std::string var, double value, std::string key) {
  addMessage(VarDataPair::make(var, value, key));
}

void IvPBehavior::postBoolMessage(std::string var, bool value, std::string key) {
  postMessage(var, std::string(value ? "true" : "false"), key);
}

void IvPBehavior::postIntMessage(std::string var, double value, std::string key) {
  postMessage(var, std::round(value), key);
}

void IvPBehavior::postRepeatableMessage(std::string var, std::string value) {
  postMessage(var, value, "repeatable");
}

void IvPBehavior::postRepeatableMessage(std::string var, double value) {
  postMessage(var, value, "repeatable");
}

void IvPBehavior::postWMessage(std::string message) { postMessage("BHV_WARNING", message); }

void IvPBehavior::postEMessage(std::string message) {
  m_state_ok = false;
  postMessage("BHV_ERROR", message);
}
