// A helm in DRIVE holding this build's behavior plugins, for tests that drive behaviors as
// the helm does: configure from .bhv text, mail, iterate in simulated seconds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "BehaviorRegistry.h"
#include "HelmEngine.h"
#include "IvPDomain.h"

class PluginHelm {
 public:
  // Plugins come from IVP_BEHAVIOR_DIRS (the test's environment); `bhv` is read as the file
  // "test.bhv", so configuration problems read "test.bhv:<line>: ...".
  PluginHelm(const std::string& bhv, const IvPDomain& domain, const std::string& ownship = "alpha");

  const std::vector<std::string>& problems() const { return m_engine->getConfigProblems(); }
  const BehaviorRegistry& registry() const { return m_registry; }

  // Mail stamped with the current time, seen by the next step().
  void mail(const std::string& var, double value);
  void mail(const std::string& var, const std::string& value);
  // One iteration, `dt` seconds after the previous one.
  HelmIterationResult step(double dt = 1);
  double now() const { return m_now; }

 private:
  BehaviorRegistry m_registry;
  std::unique_ptr<HelmEngine> m_engine;
  double m_now = 0;
};

// The last value posted to `var` in the iteration, "" if none.
std::string lastPost(const HelmIterationResult& result, const std::string& var);
