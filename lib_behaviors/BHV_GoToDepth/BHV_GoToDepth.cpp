// Drives to a sequence of depths, holding each for its time once achieved (guide ch. 33).
#include <string>

#include "BuildUtils.h"
#include "DepthSchedule.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_GoToDepth : public IvPBehavior {
 public:
  explicit BHV_GoToDepth(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "gotodepth");
    m_domain = subDomain(m_domain, "depth");
    addInfoVars("NAV_DEPTH");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "depth") {
      if (m_schedule.setLevels(value)) return true;
      setParamError("expected depth,secs:depth,secs:... with non-negative numbers");
      return false;
    }
    if (param == "capture_delta") {
      double delta = 0;
      if (!setPosDoubleOnString(delta, value)) return false;
      m_schedule.setCaptureDelta(delta);
      return true;
    }
    if (param == "repeat") {
      int repeat = 0;
      if (!setIntOnString(repeat, value) || repeat < 0) return false;
      m_schedule.setRepeat(repeat);
      return true;
    }
    // The guide: the variable is named with a GTD_ prefix.
    if (param == "capture_flag") {
      if (value.empty() || strContainsWhite(value)) return false;
      m_capture_var = "GTD_" + value;
      return true;
    }
    return false;
  }

  void onIdleToRunState() override { m_schedule.forgetPreviousDepth(); }

  IvPFunction* onRunState() override {
    if (m_schedule.empty()) {
      postEMessage("no depth given (depth = depth,secs:...)");
      return nullptr;
    }
    bool ok = false;
    const double depth = getBufferDoubleVal("NAV_DEPTH", ok);
    if (!ok) {
      postWMessage("No ownship depth (NAV_DEPTH) in info_buffer.");
      return nullptr;
    }
    const DepthSchedule::Step step = m_schedule.update(depth, getBufferCurrTime());
    // Each capture is news, even a count repeated after a perpetual restart.
    if (step.captured && !m_capture_var.empty())
      postIntMessage(m_capture_var, ++m_captures, "repeatable");
    if (step.finished) {
      // A perpetual behavior starts over, its capture count too (guide 33.2.1).
      setComplete();
      if (isPerpetual()) m_captures = 0;
      return nullptr;
    }
    // The shape of BHV_ConstantDepth's preference, around the current target.
    ZAIC_PEAK zaic(m_domain, "depth");
    zaic.setParams(m_schedule.target(), 3, 100, 50, 0, 100);
    IvPFunction* ipf = zaic.extractIvPFunction();
    if (!ipf) postWMessage("ZAIC problems: " + zaic.getWarnings());
    return ipf;
  }

 private:
  DepthSchedule m_schedule;
  std::string m_capture_var;
  int m_captures = 0;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_GoToDepth(domain);
}
