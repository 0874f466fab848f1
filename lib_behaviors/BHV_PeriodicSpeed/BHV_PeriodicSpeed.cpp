// Alternates a busy spell, preferring period_speed, with a lazy one, preferring nothing
// (guide ch. 27): an AUV slowed now and then to hear its acoustic modem better.
#include <cmath>
#include <string>

#include "BuildUtils.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_PeriodicSpeed : public IvPBehavior {
 public:
  explicit BHV_PeriodicSpeed(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "periodic_speed");
    m_domain = subDomain(m_domain, "speed");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    if (param == "period_busy") return setNonNegDoubleOnString(m_period_busy, value);
    if (param == "period_lazy") return setNonNegDoubleOnString(m_period_lazy, value);
    if (param == "period_speed") return setNonNegDoubleOnString(m_speed, value);
    if (param == "peakwidth") return setNonNegDoubleOnString(m_peakwidth, value);
    if (param == "basewidth") return setNonNegDoubleOnString(m_basewidth, value);
    if (param == "summit_delta" || param == "summitdelta")
      return setNonNegDoubleOnString(m_summit_delta, value);
    if (param == "initially_busy") return setBooleanOnString(m_initially_busy, value);
    if (param == "reset_upon_running") return setBooleanOnString(m_reset_upon_running, value);
    return false;
  }

  // Without reset_upon_running the spells count from helm engagement, running or not.
  void onHelmStart() override {
    if (!m_reset_upon_running) restart();
  }

  void onIdleState() override {
    if (!m_reset_upon_running && m_started) advance();
  }

  void onIdleToRunState() override {
    if (m_reset_upon_running) m_started = false;
  }

  IvPFunction* onRunState() override {
    if (!m_started) restart();
    advance();
    if (!m_busy) return nullptr;
    ZAIC_PEAK zaic(m_domain, "speed");
    zaic.setParams(m_speed, m_peakwidth, m_basewidth, m_summit_delta, 0, 100);
    IvPFunction* ipf = zaic.extractIvPFunction();
    if (!ipf) postWMessage("ZAIC problems: " + zaic.getWarnings());
    return ipf;
  }

 private:
  void restart() {
    m_started = true;
    m_busy = m_initially_busy;
    m_spell_start = getBufferCurrTime();
    m_busy_count = m_busy ? 1 : 0;
    postIntMessage("PS_BUSY_COUNT", m_busy_count);
  }

  // Switches spells whose time is up, then posts what remains of the current one.
  void advance() {
    const double now = getBufferCurrTime();
    const double period = m_busy ? m_period_busy : m_period_lazy;
    if (now - m_spell_start >= period) {
      m_busy = !m_busy;
      m_spell_start = now;
      if (m_busy) postIntMessage("PS_BUSY_COUNT", ++m_busy_count);
    }
    const double left =
        std::max(0.0, (m_busy ? m_period_busy : m_period_lazy) - (now - m_spell_start));
    // Whole seconds until less than one is left (guide 27.2), to keep the posts few.
    const double shown = left >= 1 ? std::round(left) : std::round(left * 100) / 100;
    postMessage("PS_PENDING_BUSY", m_busy ? 0.0 : shown);
    postMessage("PS_PENDING_LAZY", m_busy ? shown : 0.0);
  }

  double m_period_busy = 0;
  double m_period_lazy = 0;
  double m_speed = 0;
  double m_peakwidth = 0;
  double m_basewidth = 0;
  double m_summit_delta = 25;
  bool m_initially_busy = false;
  bool m_reset_upon_running = true;

  bool m_started = false;
  bool m_busy = false;
  double m_spell_start = 0;
  int m_busy_count = 0;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_PeriodicSpeed(domain);
}
