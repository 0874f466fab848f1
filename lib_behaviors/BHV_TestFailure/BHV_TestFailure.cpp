// A behavior that fails on purpose (guide ch. 37), to show a standby helm taking over (the
// Kilo mission, ch. 20): it crashes the helm, or hangs it for some seconds, when it
// completes, i.e. when its `duration` runs out (Kilo: duration = 120 after deployment).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "IvPBehavior.h"
#include "MBUtils.h"

namespace {

class BHV_TestFailure : public IvPBehavior {
 public:
  explicit BHV_TestFailure(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "test_failure");
  }

  // failure_type = crash | hang[,secs] | burn[,secs] (burn is the original's other name for
  // hang; Kilo's file says burn,3).
  bool setParam(std::string param, std::string value) override {
    if (tolower(stripBlankEnds(param)) != "failure_type") return false;
    std::string secs = tolower(stripBlankEnds(value));
    const std::string type = stripBlankEnds(biteString(secs, ','));
    secs = stripBlankEnds(secs);
    if (type == "crash" && secs.empty()) {
      m_crash = true;
      return true;
    }
    if (type != "hang" && type != "burn") {
      setParamError("expected crash, hang[,secs] or burn[,secs]");
      return false;
    }
    double hang = 3;
    if (!secs.empty() && !setNonNegDoubleOnString(hang, secs)) {
      setParamError("expected a non-negative number of seconds after " + type);
      return false;
    }
    m_crash = false;
    m_hang_secs = hang;
    return true;
  }

  void onCompleteState() override {
    if (m_crash) {
      std::fprintf(stderr, "BHV_TestFailure %s: crashing the helm as configured\n",
                   m_descriptor.c_str());
      std::abort();
    }
    // Seconds of the wall clock, whatever the time warp: the helm's thread does nothing
    // else meanwhile, which is all a hang is. A sleep rather than the original's busy loop
    // leaves the processor to the standby helm and the simulator.
    std::this_thread::sleep_for(std::chrono::duration<double>(m_hang_secs));
  }

 private:
  bool m_crash = true;  // the guide's default
  double m_hang_secs = 3;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_TestFailure(domain);
}
