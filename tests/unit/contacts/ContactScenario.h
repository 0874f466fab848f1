// A helm holding contact behaviors, fed as a vehicle would be: ownship's NAV_* and the
// contact's NODE_REPORT before each step, both moving on straight legs between steps unless
// told otherwise. For the behavior tests of this folder.
#pragma once

#include <cmath>
#include <string>

#include "AngleUtils.h"
#include "CPAEngine.h"
#include "MBUtils.h"
#include "PluginHelm.h"

struct ContactScenario {
  PluginHelm helm;
  MotionState os{0, 0, 0, 2};
  MotionState cn;
  std::string contact = "ben";
  std::string group = "blue";
  bool report_contact = true;

  ContactScenario(const std::string& bhv, MotionState contact_state,
                  const IvPDomain& domain = courseSpeedDomain())
      : helm(bhv, domain, "abe"), cn(contact_state) {
    for (const auto& p : helm.problems()) throw std::runtime_error(p);
  }

  std::string report() const {
    return "NAME=" + contact + ",X=" + std::to_string(cn.x) + ",Y=" + std::to_string(cn.y) +
           ",SPD=" + std::to_string(cn.speed) + ",HDG=" + std::to_string(cn.heading) +
           ",TYPE=kayak,GROUP=" + group + ",TIME=" + std::to_string(helm.now() + 1000);
  }
  // One step of dt seconds: the states are mailed first, then the helm iterates.
  HelmIterationResult step(double dt = 0.25) {
    helm.mail("NAV_X", os.x);
    helm.mail("NAV_Y", os.y);
    helm.mail("NAV_HEADING", os.heading);
    helm.mail("NAV_SPEED", os.speed);
    if (report_contact) helm.mail("NODE_REPORT", report());
    return helm.step(dt);
  }
  // The CPA (over 60 s) ownship would get on the helm's decision.
  static double cpaOfDecision(const MotionState& os, const MotionState& cn,
                              HelmIterationResult& r) {
    return CPAEngine(os, cn).evalCPA(r.decision["course"], r.decision["speed"], 60);
  }
  double cpaOfDecision(HelmIterationResult& r) const { return cpaOfDecision(os, cn, r); }
};

// The priority weight the helm gave behavior `name` this iteration (0 when it made none).
inline double pwtOf(const HelmIterationResult& r, const std::string& name) {
  for (const auto& b : r.behaviors)
    if (b.name == name && b.produced) return b.pwt;
  return 0;
}
