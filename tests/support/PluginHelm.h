// A helm in DRIVE holding this build's behavior plugins, for tests that drive behaviors as
// the helm does: configure from .bhv text, mail and ownship positions, iterate in simulated
// seconds, and look at the posts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "BehaviorRegistry.h"
#include "HelmEngine.h"
#include "IvPDomain.h"

// course 0..359 (1 degree steps) and speed 0..4 m/s in `speed_points` points (41: 0.1 m/s
// steps), and with `optional_depth` an optional depth 0..500 (1 m steps).
IvPDomain courseSpeedDomain(unsigned int speed_points = 41, bool optional_depth = false);

class PluginHelm {
 public:
  // Plugins come from IVP_BEHAVIOR_DIRS (the test's environment; throws std::runtime_error
  // when it is unset); `bhv` is read as the file "test.bhv", so configuration problems read
  // "test.bhv:<line>: ...". Libraries that fail to load (others' stale builds, say) are in
  // loadErrors(); a behavior type they leave unknown shows up as a configuration problem.
  PluginHelm(const std::string& bhv, const IvPDomain& domain, const std::string& ownship = "alpha");
  // The same over courseSpeedDomain(), ownship "alpha".
  explicit PluginHelm(const std::string& bhv) : PluginHelm(bhv, courseSpeedDomain()) {}

  HelmEngine& engine() { return *m_engine; }
  const std::vector<std::string>& problems() const { return m_engine->getConfigProblems(); }
  const std::vector<std::string>& loadErrors() const { return m_load_errors; }
  const BehaviorRegistry& registry() const { return m_registry; }

  // Mail stamped with the current time, seen by the next step().
  void mail(const std::string& var, double value);
  void mail(const std::string& var, const std::string& value);
  // One iteration, `dt` seconds after the previous one.
  HelmIterationResult step(double dt = 1);
  // The same with ownship at (x, y) (NAV_X, NAV_Y, stamped with the new time) first.
  HelmIterationResult stepAt(double x, double y, double dt = 1);
  double now() const { return m_now; }

 private:
  BehaviorRegistry m_registry;
  std::unique_ptr<HelmEngine> m_engine;
  std::vector<std::string> m_load_errors;
  double m_now = 0;
};

// The text of a fixture mission's file, $MOOSIVP_SHARED/fixtures/missions/<rel> (for
// example "s4_delta/delta.bhv"); throws std::runtime_error when it cannot be read. Only
// for test executables registered NEEDS_SHARED.
std::string fixtureMissionFile(const std::string& rel);
// Whether `spec` is a VIEW_POLYGON ring of `radius` around (x, y), within 0.5 m (for the
// circles StationKeep draws).
bool isRingAround(const std::string& spec, double x, double y, double radius);
// Every value posted to `var` in the iteration, in order, as text.
std::vector<std::string> postsOf(const HelmIterationResult& result, const std::string& var);
// The last value posted to `var` in the iteration that contains `contains`, "" if none.
std::string lastPost(const HelmIterationResult& result, const std::string& var,
                     const std::string& contains = "");
