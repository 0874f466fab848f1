#include "SubscriptionSet.h"

#include <sstream>

#include "WildcardMatch.h"

bool SubscriptionSet::add(const std::string& var, double interval) {
  if (var.empty()) return false;
  vars_[var] = interval < 0 ? 0 : interval;
  return true;
}

bool SubscriptionSet::add(const std::string& var_pattern, const std::string& app_pattern,
                          double interval) {
  if (var_pattern.empty() || app_pattern.empty()) return false;
  wildcards_[{var_pattern, app_pattern}] = interval < 0 ? 0 : interval;
  return true;
}

bool SubscriptionSet::remove(const std::string& var) { return vars_.erase(var) != 0; }

bool SubscriptionSet::remove(const std::string& var_pattern, const std::string& app_pattern) {
  return wildcards_.erase({var_pattern, app_pattern}) != 0;
}

bool SubscriptionSet::covers(const std::string& var, const std::string& source) const {
  if (vars_.count(var)) return true;
  for (const auto& [patterns, interval] : wildcards_)
    if (wildcardMatch(patterns.first, var) && wildcardMatch(patterns.second, source)) return true;
  return false;
}

std::vector<CMOOSMsg> SubscriptionSet::registrationMessages(const std::string& client_name) const {
  std::vector<CMOOSMsg> out;
  for (const auto& [var, interval] : vars_) out.push_back(registerMessage(var, interval));
  for (const auto& [patterns, interval] : wildcards_)
    out.push_back(wildcardMessage(patterns.first, patterns.second, interval, client_name, true));
  return out;
}

CMOOSMsg SubscriptionSet::registerMessage(const std::string& var, double interval) {
  return CMOOSMsg(MOOS_REGISTER, var, interval < 0 ? 0 : interval);
}

CMOOSMsg SubscriptionSet::unregisterMessage(const std::string& var) {
  return CMOOSMsg(MOOS_UNREGISTER, var, 0.0);
}

CMOOSMsg SubscriptionSet::wildcardMessage(const std::string& var_pattern,
                                          const std::string& app_pattern, double interval,
                                          const std::string& client_name, bool add) {
  // Numbers in default stream format (6 significant digits), as the DB expects (spec §3.6).
  std::ostringstream spec;
  spec << "AppPattern=" << app_pattern << ",VarPattern=" << var_pattern
       << ",Interval=" << (add ? (interval < 0 ? 0 : interval) : 0.0);
  CMOOSMsg msg(add ? MOOS_WILDCARD_REGISTER : MOOS_WILDCARD_UNREGISTER, client_name, spec.str());
  return msg;
}
