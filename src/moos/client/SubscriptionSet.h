// The subscriptions a client holds: single variables with their intervals and wildcard
// (variable pattern, app pattern) filters. The client keeps this record across reconnects
// and rebuilds the REGISTER / WILDCARD_REGISTER messages from it (spec §9.2), which the
// reference leaves to each application.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "MOOSMsg.h"

class SubscriptionSet {
 public:
  // Each returns false when the request is malformed (empty name or pattern).
  bool add(const std::string& var, double interval);
  bool add(const std::string& var_pattern, const std::string& app_pattern, double interval);
  // Return false if there was no such subscription.
  bool remove(const std::string& var);
  bool remove(const std::string& var_pattern, const std::string& app_pattern);

  bool has(const std::string& var) const { return vars_.count(var) != 0; }
  bool empty() const { return vars_.empty() && wildcards_.empty(); }
  // True if mail on `var` from `source` is covered by a subscription.
  bool covers(const std::string& var, const std::string& source) const;

  const std::map<std::string, double>& vars() const { return vars_; }
  const std::map<std::pair<std::string, std::string>, double>& wildcards() const {
    return wildcards_;
  }

  // The wire messages that establish every subscription (source and time left for the
  // caller to stamp), in name order.
  std::vector<CMOOSMsg> registrationMessages(const std::string& client_name) const;

  static CMOOSMsg registerMessage(const std::string& var, double interval);
  static CMOOSMsg unregisterMessage(const std::string& var);
  static CMOOSMsg wildcardMessage(const std::string& var_pattern, const std::string& app_pattern,
                                  double interval, const std::string& client_name, bool add);

 private:
  std::map<std::string, double> vars_;
  std::map<std::pair<std::string, std::string>, double> wildcards_;  // (var, app) -> interval
};
