// Closes range to a contact (users guide ch. 40): candidates are rated by a blend of the
// immediate rate of closure (IROC, patience 0: head at the contact) and the CPA of the
// candidate leg (patience 100: the fastest intercept), built with the Reflector. The
// priority is full at and beyond pwt_outer_dist and falls to zero at pwt_inner_dist, so a
// Shadow behavior can take over as the range closes (40.2); beyond giveup_dist the pursuit
// stops, with giveupflag and pursueflag posted as the range crosses it (40.3).
#include <algorithm>
#include <cmath>
#include <optional>

#include "AOF.h"
#include "AngleUtils.h"
#include "BuildUtils.h"
#include "CPAEngine.h"
#include "IvPContactBehavior.h"
#include "MBUtils.h"
#include "OF_Reflector.h"
#include "VarDataPair.h"

namespace {

// The blend of IROC and CPA utilities over course x speed, each 0..100.
class AOF_CutRange : public AOF {
 public:
  AOF_CutRange(IvPDomain domain, const MotionState& os, const MotionState& cn, double patience,
               double time_on_leg)
      : AOF(std::move(domain)),
        m_cpa(os, cn),
        m_bearing(relAng(os.x, os.y, cn.x, cn.y)),
        m_patience(patience / 100),
        m_tol(time_on_leg) {
    const int s = m_domain.getIndex("speed");
    m_max_speed = s >= 0 ? std::max(1e-9, m_domain.getVarHigh(s)) : 1;
  }

  double evalPoint(std::vector<double> point) override {
    const double h = extract("course", point);
    const double v = extract("speed", point);
    // Speed towards where the contact is now, from -max to +max speed.
    const double iroc = speedInHeading(h, v, m_bearing);
    const double u_iroc = 50 * (iroc / m_max_speed + 1);
    // The closer the candidate leg comes, the better, relative to today's range.
    const double range = std::max(1e-9, m_cpa.range());
    const double u_cpa = 100 * std::clamp(1 - m_cpa.evalCPA(h, v, m_tol) / range, 0.0, 1.0);
    return (1 - m_patience) * u_iroc + m_patience * u_cpa;
  }

 private:
  CPAEngine m_cpa;
  double m_bearing;
  double m_patience;
  double m_tol;
  double m_max_speed = 1;
};

class BHV_CutRange : public IvPContactBehavior {
 public:
  explicit BHV_CutRange(IvPDomain domain) : IvPContactBehavior(subDomain(domain, "course,speed")) {}

  bool setParam(std::string param, std::string value) override {
    if (IvPContactBehavior::setParam(param, value)) return true;
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "patience") {
      double p = 0;
      if (!setDoubleOnString(p, value) || p < 0 || p > 100) return false;
      m_patience = p;
      return true;
    }
    if (param == "giveup_dist" || param == "giveup_range")
      return setNonNegDoubleOnString(m_giveup_dist, value);
    if (param == "pwt_inner_dist" || param == "pwt_inner_range")
      return setNonNegDoubleOnString(m_pwt_inner, value);
    if (param == "pwt_outer_dist" || param == "pwt_outer_range")
      return setNonNegDoubleOnString(m_pwt_outer, value);
    if (param == "pursueflag" || param == "giveupflag") {
      auto flag = VarDataPair::parseFlag(value);
      if (!flag) return false;
      flag->key = "repeatable";
      (param == "pursueflag" ? m_pursue_flags : m_giveup_flags).push_back(*flag);
      return true;
    }
    return false;
  }

  IvPFunction* onRunState() override {
    if (!updatePlatformInfo()) return nullptr;
    const double range = m_rel.range;
    // Pursuit is given up beyond giveup_dist (0: never); the flags mark the crossings.
    const bool pursuing = m_giveup_dist <= 0 || range <= m_giveup_dist;
    if (m_giveup_dist > 0 && m_pursuing && pursuing != *m_pursuing)
      postFlagList(pursuing ? m_pursue_flags : m_giveup_flags);
    m_pursuing = pursuing;
    // Inverted: full priority far out, none at pwt_inner_dist (guide Fig. 111).
    double fraction = 1;
    if (range <= m_pwt_inner)
      fraction = 0;
    else if (range < m_pwt_outer)
      fraction = (range - m_pwt_inner) / (m_pwt_outer - m_pwt_inner);
    if (!pursuing) fraction = 0;
    applyPriorityFraction(fraction);
    postBearingLine(fraction);
    postRunXFlags();
    if (fraction <= 0) return nullptr;
    AOF_CutRange aof(m_domain, m_os, m_cn, m_patience, m_time_on_leg);
    OF_Reflector reflector(&aof);
    reflector.setParam("uniform_piece", "discrete @ course:10,speed:4");
    if (reflector.create() <= 0) {
      postWMessage("Unable to build the cut-range function: " + reflector.getWarnings());
      return nullptr;
    }
    return reflector.extractIvPFunction();
  }

 private:
  double m_patience = 0;
  double m_giveup_dist = 0;
  double m_pwt_inner = 0;
  double m_pwt_outer = 0;
  std::vector<VarDataPair> m_pursue_flags, m_giveup_flags;
  std::optional<bool> m_pursuing;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_CutRange(domain);
}
