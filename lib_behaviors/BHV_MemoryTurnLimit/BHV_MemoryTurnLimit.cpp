// Keeps the vehicle from turning back over its own path, towed gear in mind (guide ch. 34):
// headings within turn_range of the average of the last memory_time seconds are preferred,
// headings beyond it are penalised sharply.
#include <cmath>
#include <optional>
#include <string>

#include "BuildUtils.h"
#include "HeadingHistory.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_MemoryTurnLimit : public IvPBehavior {
 public:
  explicit BHV_MemoryTurnLimit(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "mem_turn_limit");
    m_domain = subDomain(m_domain, "course");
    addInfoVars("NAV_HEADING");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    if (param == "memory_time") {
      if (!setPosDoubleOnString(m_memory_time, value)) return false;
      m_history.setMemoryTime(m_memory_time);
      return true;
    }
    if (param == "turn_range") return setPosDoubleOnString(m_turn_range, value);
    return false;
  }

  // The vehicle's heading history is kept idle or running: a behavior that starts running
  // mid-transit knows where the vehicle has been heading.
  void onIdleState() override { remember(); }

  IvPFunction* onRunState() override {
    const std::optional<double> avg = remember();
    // Either parameter unset (-1): no objective function (guide Listing 34.11).
    if (m_memory_time <= 0 || m_turn_range <= 0 || !avg) return nullptr;
    postIntMessage("MEM_TURN_AVG", *avg);
    // Nearly flat within turn_range of the average (a slight pull toward it only breaks
    // ties), falling to nothing over the next 10 degrees.
    ZAIC_PEAK zaic(m_domain, "course");
    zaic.setParams(*avg, m_turn_range, 10, 5, 0, 100);
    zaic.setValueWrap(true);
    IvPFunction* ipf = zaic.extractIvPFunction();
    if (!ipf) postWMessage("ZAIC problems: " + zaic.getWarnings());
    return ipf;
  }

 private:
  std::optional<double> remember() {
    bool ok = false;
    const double heading = getBufferDoubleVal("NAV_HEADING", ok);
    if (ok) m_history.add(getBufferCurrTime(), heading);
    return m_history.average();
  }

  double m_memory_time = -1;
  double m_turn_range = -1;
  HeadingHistory m_history;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_MemoryTurnLimit(domain);
}
