// Collision avoidance by the COLREGS (users guide ch. 39). The same contact handling,
// priority policy and alert request as AvoidCollision (ch. 38), and a mode per encounter
// (ColregsSituation): head-on, give-way, stand-on, overtaking, in extremis or plain CPA.
// The give-way, head-on and overtaking modes rate candidates by CPA with the rule's
// penalty (ColregsObjective, through the Reflector); stand-on holds the present course and
// speed (two ZAIC_PEAKs, coupled) until the contact opens, or until in extremis.
//
// One class behind four plugin names: BHV_AvdColregs, BHV_AvdColregsV17, BHV_AvdColregsV19
// (giveaway_bow_dist, new in V19 per the guide) and BHV_AvdColregsV22, which also posts the
// COL22_* summaries the original's V22 makes (docs/avdcolregs.md).
#pragma once

#include <string>

#include "AOF_ContactCPA.h"
#include "CPARefinery.h"
#include "ColregsSituation.h"
#include "IvPContactBehavior.h"

class BHV_AvdColregs : public IvPContactBehavior {
 public:
  BHV_AvdColregs(IvPDomain domain, const std::string& type_name);
  bool setParam(std::string param, std::string value) override;
  void onSetParamComplete() override;
  void onHelmStart() override;
  IvPFunction* onRunState() override;
  void onIdleState() override;
  // Adds FULL_MODE ("cpa:none") and MODE_ID.
  std::string expandMacros(std::string text) const override;

  const ColregsState& state() const { return m_state; }

 private:
  IvPFunction* buildFunction();
  IvPFunction* standOnFunction();
  void postMode(double fraction);
  std::string perContact(const std::string& var) const;

  bool m_v22 = false;
  double m_completed_dist = 500;
  CPAUtilityRamp m_ramp;
  double m_pwt_inner = 50;
  double m_pwt_outer = 200;
  PriorityGrade m_grade = PriorityGrade::Quasi;
  bool m_no_alert_request = false;
  double m_giveaway_bow_dist = 0;  // 0: never cross the bow while giving way
  bool m_post_per_contact_info = false;
  CPABuildOptions m_build{false};

  ColregsState m_state;
  std::string m_last_mode_posted;
};
