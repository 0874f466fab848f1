// The objective of a COLREGS mode over course x speed: the CPA utility of AOF_ContactCPA,
// with the candidates the rule of the mode forbids (or frowns on) kept to a fraction of it.
//   headon:     the contact must pass down ownship's port side, and the turn must not be to
//               port (rule 14: both alter to starboard, pass port to port);
//   giveway:    no crossing ahead of the contact's bow (unless farther ahead than
//               giveaway_bow_dist, when set), no turn to port (rules 15, 16);
//   overtaking: no crossing of the overtaken contact's bow within max_util_cpa_dist (13);
//   otherwise:  the CPA utility alone.
#pragma once

#include "AOF_ContactCPA.h"
#include "ColregsSituation.h"

class ColregsObjective : public AOF_ContactCPA {
 public:
  ColregsObjective(IvPDomain domain, const CPAEngine& engine, CPAUtilityRamp ramp,
                   double time_on_leg, ColregsMode mode, double giveaway_bow_dist);

  double evalIndex(int course_ix, int speed_ix) const override;
  int plateauClass(int course_ix, int speed_ix) const override;
  // Whether the rule of the mode allows the candidate.
  bool ruleAllows(int course_ix, int speed_ix) const;

  // What a candidate the rule frowns on keeps of its CPA utility.
  static constexpr double kPenalty = 0.2;
  // A turn to port smaller than this (degrees) is not held against a candidate.
  static constexpr double kPortTurnSlack = 5;

 private:
  ColregsMode m_mode;
  double m_giveaway_bow_dist;
};
