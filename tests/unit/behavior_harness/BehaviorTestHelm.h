// A helm engine in DRIVE with this build's behavior plugins (IVP_BEHAVIOR_DIRS), for
// helm-level behavior tests: configure from .bhv text, feed mail and ownship positions,
// iterate on a test clock, and look at the posts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"

class BehaviorTestHelm {
 public:
  struct Options {
    std::string ownship = "alpha";
    unsigned int speed_points = 41;  // over 0..4 m/s: 0.1 m/s steps
    bool depth = false;              // adds an optional depth 0..500 (1 m steps)
  };
  // Throws std::runtime_error when IVP_BEHAVIOR_DIRS is unset. Libraries that fail to load
  // (others' stale builds, say) are in loadErrors(); a behavior type they leave unknown
  // shows as a configuration problem.
  BehaviorTestHelm(const std::string& bhv_text, Options options);
  explicit BehaviorTestHelm(const std::string& bhv_text) : BehaviorTestHelm(bhv_text, Options()) {}

  HelmEngine& engine() { return *m_engine; }
  const std::vector<std::string>& problems() const { return m_engine->getConfigProblems(); }
  const std::vector<std::string>& loadErrors() const { return m_load_errors; }
  double now() const { return m_now; }

  void mail(const std::string& var, const std::string& value);
  void mail(const std::string& var, double value);
  // Advances the clock by dt seconds and runs one iteration.
  HelmIterationResult step(double dt = 1);
  // The same with ownship at (x, y) (NAV_X, NAV_Y) first.
  HelmIterationResult stepAt(double x, double y, double dt = 1);

  // The last value posted to `var` in `r` that contains `contains`, "" if none.
  static std::string lastPost(const HelmIterationResult& r, const std::string& var,
                              const std::string& contains = "");

 private:
  BehaviorRegistry m_registry;
  std::unique_ptr<HelmEngine> m_engine;
  std::vector<std::string> m_load_errors;
  double m_now = 0;
};
