// A timer between condition events and end flags (guide ch. 36): only the superclass
// machinery, plus the accumulated idle and running times in TIMER_IDLE / TIMER_RUNNING.
#include "IvPBehavior.h"

namespace {

class BHV_Timer : public IvPBehavior {
 public:
  explicit BHV_Timer(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "bhv_timer");
  }
  // Never produces a function, so the timer is never active.
  IvPFunction* onRunState() override {
    accumulate(m_running);
    return nullptr;
  }
  void onIdleState() override { accumulate(m_idle); }

 private:
  // Adds the time since the previous call to `total`, then posts both totals; whole
  // seconds keep the duplication filter effective.
  void accumulate(double& total) {
    const double now = getBufferCurrTime();
    if (m_last_time >= 0) total += now - m_last_time;
    m_last_time = now;
    postIntMessage("TIMER_IDLE", m_idle);
    postIntMessage("TIMER_RUNNING", m_running);
  }

  double m_idle = 0;
  double m_running = 0;
  double m_last_time = -1;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Timer(domain);
}
