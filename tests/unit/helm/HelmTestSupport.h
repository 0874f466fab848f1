// Building a helm engine from .bhv text and reading its posts, for the engine tests.
#pragma once

#include <boost/test/unit_test.hpp>
#include <memory>

#include "BehaviorFileReader.h"
#include "HelmEngine.h"
#include "TestBehaviors.h"

inline IvPDomain speedCourseDomain() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 3, 16);
  return d;
}

struct HelmFixture {
  BehaviorRegistry registry;
  std::unique_ptr<HelmEngine> helm;
  double now = 0;

  explicit HelmFixture(const std::string& bhv, HelmOptions options = {}) {
    registerTestBehaviors(registry);
    if (options.domain.size() == 0) {
      options.domain.addDomain("speed", 0, 3, 16);
    }
    if (options.ownship.empty()) options.ownship = "alpha";
    helm = std::make_unique<HelmEngine>(options, registry);
    BehaviorFile file;
    BehaviorFileReader(file).readText(bhv, "test.bhv");
    helm->configure(file);
  }

  HelmIterationResult step(double dt = 1) {
    now += dt;
    return helm->iterate(now);
  }
  void mail(const std::string& var, const std::string& value) {
    helm->setCurrTime(now);
    helm->handleMail(var, value, now);
  }
  void mail(const std::string& var, double value) {
    helm->setCurrTime(now);
    helm->handleMail(var, value, now);
  }
};

// Every value posted to `var`, as text, in order.
inline std::vector<std::string> postsOf(const HelmIterationResult& r, const std::string& var) {
  std::vector<std::string> out;
  for (const auto& p : r.posts)
    if (p.var == var) out.push_back(p.valueText());
  return out;
}

inline bool posted(const HelmIterationResult& r, const std::string& var, const std::string& value) {
  for (const auto& v : postsOf(r, var))
    if (v == value) return true;
  return false;
}
