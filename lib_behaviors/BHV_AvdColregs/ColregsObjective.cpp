#include "ColregsObjective.h"

#include <cmath>

#include "AngleUtils.h"

ColregsObjective::ColregsObjective(IvPDomain domain, const CPAEngine& engine, CPAUtilityRamp ramp,
                                   double time_on_leg, ColregsMode mode, double giveaway_bow_dist)
    : AOF_ContactCPA(std::move(domain), engine, ramp, time_on_leg),
      m_mode(mode),
      m_giveaway_bow_dist(giveaway_bow_dist) {}

bool ColregsObjective::ruleAllows(int ci, int si) const {
  if (m_mode != ColregsMode::HeadOn && m_mode != ColregsMode::GiveWay &&
      m_mode != ColregsMode::Overtaking)
    return true;
  const double h = courseValue(ci);
  const double v = speedValue(si);
  const double rad = degToRadians(h);
  const double sh = std::sin(rad), ch = std::cos(rad);
  const double vx = sh * v, vy = ch * v;
  const double turn = headingDelta(engine().ownship().heading, h);  // + starboard
  switch (m_mode) {
    case ColregsMode::HeadOn:
      // The contact to port at the closest approach, and no turn to port.
      return turn >= -kPortTurnSlack && engine().lateralAtCPA(sh, ch, vx, vy, timeOnLeg()) < 0;
    case ColregsMode::GiveWay: {
      if (turn < -kPortTurnSlack) return false;
      double ahead = 0;
      if (!engine().crossesBowByVelocity(vx, vy, timeOnLeg(), ahead)) return true;
      return m_giveaway_bow_dist > 0 && ahead >= m_giveaway_bow_dist;
    }
    case ColregsMode::Overtaking: {
      double ahead = 0;
      if (!engine().crossesBowByVelocity(vx, vy, timeOnLeg(), ahead)) return true;
      return ahead >= ramp().max_util_cpa_dist;
    }
    default:
      return true;
  }
}

double ColregsObjective::evalIndex(int ci, int si) const {
  const double u = AOF_ContactCPA::evalIndex(ci, si);
  return ruleAllows(ci, si) ? u : u * kPenalty;
}

int ColregsObjective::plateauClass(int ci, int si) const {
  const int base = AOF_ContactCPA::plateauClass(ci, si);
  if (base < 0) return -1;
  // A collision is a collision whatever the rule; all-clear splits by the rule.
  if (base == 0) return 0;
  return ruleAllows(ci, si) ? 1 : 2;
}
