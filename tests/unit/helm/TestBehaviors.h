// Small behaviors for driving the helm engine in tests, registered in-process.
#pragma once

#include <cmath>
#include <stdexcept>

#include "BehaviorRegistry.h"
#include "IvPBehavior.h"
#include "MBUtils.h"

// Prefers `speed` (default 1) on the helm's speed variable; completes after `runs`
// onRunState calls when configured; counts the hooks it sees.
class BHV_TestSpeed;
// The most recently built BHV_TestSpeed, so a test can inspect the hooks it saw.
inline BHV_TestSpeed* last_test_speed = nullptr;

class BHV_TestSpeed : public IvPBehavior {
 public:
  explicit BHV_TestSpeed(IvPDomain domain) : IvPBehavior(domain) {
    last_test_speed = this;
    const int i = domain.getIndex("speed");
    IvPDomain sub;
    if (i >= 0) {
      const auto u = static_cast<unsigned int>(i);
      sub.addDomain("speed", domain.getVarLow(u), domain.getVarHigh(u), domain.getVarPoints(u));
    }
    m_domain = sub;
  }
  bool setParam(std::string param, std::string value) override {
    param = tolower(param);
    if (param == "speed") return setNonNegDoubleOnString(m_speed, value);
    if (param == "runs") return setIntOnString(m_runs, value);
    if (param == "say") {
      m_say = value;
      return true;
    }
    if (param == "start_say") {
      m_start_say = value;
      return true;
    }
    return false;
  }
  IvPFunction* onRunState() override {
    ++run_calls;
    if (!m_say.empty()) postMessage("SAID", m_say);
    if (m_runs > 0 && run_calls >= m_runs) {
      setComplete();
      return nullptr;
    }
    PDMap* map = new PDMap(m_domain);
    const unsigned int n = m_domain.getVarPoints(0);
    const double target = m_domain.getDiscreteVal(0, m_speed);
    for (unsigned int k = 0; k < n; ++k) {
      IvPBox box(1);
      box.setPTS(0, static_cast<int>(k), static_cast<int>(k));
      box.setWTS({0.0, 100.0 - std::fabs(target - k)});
      map->addBox(box);
    }
    return new IvPFunction(map);
  }
  void onHelmStart() override {
    if (!m_start_say.empty()) postMessage("STARTED", m_start_say);
  }
  void onIdleState() override { ++idle_calls; }
  void onIdleToRunState() override { ++idle_to_run; }
  void onRunToIdleState() override { ++run_to_idle; }

  int run_calls = 0;
  int idle_calls = 0;
  int idle_to_run = 0;
  int run_to_idle = 0;

 private:
  double m_speed = 1;
  int m_runs = 0;
  std::string m_say;
  std::string m_start_say;
};

// Throws from onRunState.
class BHV_Thrower : public IvPBehavior {
 public:
  explicit BHV_Thrower(IvPDomain domain) : IvPBehavior(domain) {}
  IvPFunction* onRunState() override { throw std::runtime_error("boom"); }
};

inline void registerTestBehaviors(BehaviorRegistry& registry) {
  registry.add("BHV_TestSpeed", [](std::string, IvPDomain d) { return new BHV_TestSpeed(d); });
  registry.add("BHV_Thrower", [](std::string, IvPDomain d) { return new BHV_Thrower(d); });
  registry.add("BHV_Null", [](std::string, IvPDomain) -> IvPBehavior* { return nullptr; });
}
