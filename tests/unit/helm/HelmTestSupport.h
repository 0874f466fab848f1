// Building a helm engine from .bhv text and reading its posts, for the engine tests.
#pragma once

#include <boost/test/unit_test.hpp>
#include <memory>

#include "BehaviorFileReader.h"
#include "HelmEngine.h"
#include "ModeSet.h"
#include "TestBehaviors.h"

// The value of the nth `name = value` line of a behavior block, "<none>" without one.
inline std::string paramValue(const BehaviorSpec& spec, const std::string& name, int nth = 0) {
  for (const auto& p : spec.params)
    if (p.param == name && nth-- == 0) return p.value;
  return "<none>";
}

// The mode set of a file read without problems.
inline ModeSet modesOfFile(const BehaviorFile& file) {
  BOOST_REQUIRE(file.ok());
  ModeSet modes;
  std::vector<FileProblem> problems;
  modes.build(file.modes, problems);
  BOOST_REQUIRE(problems.empty());
  return modes;
}

inline std::string modeOf(const ModeSet& modes, LogicValueMap vars) {
  return modes.evaluate(vars)["MODE"];
}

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

  // The helm's UTC clock reads kUtcAtStart + its local time, as pHelmIvP's does.
  static constexpr double kUtcAtStart = 17979057250.0;
  HelmIterationResult step(double dt = 1) {
    now += dt;
    return helm->iterate(now, kUtcAtStart + now);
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

// The source-aux of every post to `var`, in order.
inline std::vector<std::string> auxOf(const HelmIterationResult& r, const std::string& var) {
  std::vector<std::string> out;
  for (const auto& p : r.posts)
    if (p.var == var) out.push_back(p.aux);
  return out;
}

// The variables posted, in posting order.
inline std::vector<std::string> postOrder(const HelmIterationResult& r) {
  std::vector<std::string> out;
  for (const auto& p : r.posts) out.push_back(p.var);
  return out;
}

inline bool posted(const HelmIterationResult& r, const std::string& var, const std::string& value) {
  for (const auto& v : postsOf(r, var))
    if (v == value) return true;
  return false;
}
