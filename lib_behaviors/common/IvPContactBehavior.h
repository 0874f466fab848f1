// The superclass of the contact behaviors (users guide ch. 15, Fig. 53): the contact
// parameters of Listing 15.1 (contact, decay, extrapolate, on_no_contact_ok, time_on_leg,
// bearing lines, the exclusion filter with strict_ignore and exit_on_filter_*), contact
// flags (15.3), the alert request to the contact manager (38.4), the priority policies of
// 38.5 and 40.2, and the contact's macros. The contact's state comes from the NODE_REPORT
// mail in the helm's buffer; ownship's from NAV_X, NAV_Y, NAV_HEADING and NAV_SPEED.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ContactFlag.h"
#include "ContactRelation.h"
#include "ContactTracker.h"
#include "DecayWindow.h"
#include "ExclusionFilter.h"
#include "IvPBehavior.h"
#include "MissionFlag.h"
#include "MotionState.h"

// How a range-graded priority falls from full to none (pwt_grade, guide 38.5).
enum class PriorityGrade { Linear, Quadratic, Quasi };

class IvPContactBehavior : public IvPBehavior {
 public:
  explicit IvPContactBehavior(IvPDomain domain);
  bool setParam(std::string param, std::string value) override;
  // Adds RANGE, CONTACT, CN_NAME, CN_GROUP, CN_VTYPE, ROC, OS_CN_REL_BNG, CN_OS_REL_BNG,
  // BNG_RATE, CN_SPD_IN_OS_POS, OS_FORE_OF_CN, OS_AFT_OF_CN, OS_PORT_OF_CN, OS_STAR_OF_CN,
  // CN_FORE_OF_OS, CN_AFT_OF_OS, CN_PORT_OF_OS, CN_STAR_OF_OS (guide 15.3.2), UTC and APWT
  // (the priority weight applied this iteration).
  std::string expandMacros(std::string text) const override;
  void onIdleState() override;
  void onCompleteState() override;
  // Notices a newly configured priority (see applyPriorityFraction); subclasses overriding
  // it call this one.
  void onSetParamComplete() override;

 protected:
  // Ownship and the contact as of now (the contact extrapolated from its latest report);
  // false, with a warning (or an error when on_no_contact_ok is false), when either is not
  // known. Also posts the contact flags whose events happened since the last call, and
  // completes the behavior when exit_on_filter_* asks and the contact fails the filter.
  bool updatePlatformInfo();

  // The fraction (0 to 1) of the priority at `range` for a weight that is full inside
  // `inner` and none beyond `outer`, falling between them as `grade` says.
  static double gradedPriority(double range, double inner, double outer, PriorityGrade grade);
  static bool parseGrade(const std::string& text, PriorityGrade& grade);
  // Whether a behavior with this completed_dist is done at `range`: 10 % beyond it, as the
  // original's Berta log shows (deaths at 93.7 to 94.8 m for completed_dist 85), so an
  // instance spawned by an alert at the edge of the range does not die at once.
  // Helm seconds a behavior waits for its contact's first report before it complains.
  static constexpr double kContactGrace = 2.0;
  static bool beyondCompletedDist(double range, double completed_dist) {
    return range > 1.1 * completed_dist;
  }

  // BCM_ALERT_REQUEST in the original's form, posted from onHelmStart() by templates with
  // an `updates` variable: "id=<name>, on_flag=<updates>=name=$[VNAME] # contact=$[VNAME],
  // alert_range=<a>, cpa_range=<c>" plus the behavior's own filter.
  void postAlertRequest(double alert_range, double cpa_range);

  // The bearing line from ownship to the contact, colored by `relevance` (0 to 1) through the
  // bearing_lines ramp; nothing when bearing lines are off.
  void postBearingLine(double relevance);
  void eraseBearingLine();
  // runxflags, with macros, once per iteration while running; spawnxflags once.
  void postRunXFlags();
  // The helm weighs a function with getPriorityWt(), so a range-graded behavior applies
  // fraction x its configured priority (pwt) there until the next iteration; $[APWT] shows it.
  void applyPriorityFraction(double fraction);
  double configuredPriority() const { return m_configured_pwt; }
  double appliedPriority() const { return m_applied_pwt; }

  std::string m_contact;  // as configured ("to-be-set" until a spawn names it)
  double m_time_on_leg = 60;
  bool m_extrapolate = true;
  DecayWindow m_decay;
  bool m_on_no_contact_ok = true;

  MotionState m_os;         // ownship now
  MotionState m_cn;         // the contact now, extrapolated
  ContactRecord m_cn_info;  // its latest report
  ContactRelation m_rel;    // between the two now
  bool m_have_rel = false;
  double m_first_look = -1;  // helm time of the first look for the contact's report

 private:
  void postFlag(const MissionFlag& flag);
  bool applyContactParam(const std::string& param, const std::string& value);

  ContactTracker m_tracker;
  ExclusionFilter m_filter;
  bool m_exit_on_filter_group = false;
  bool m_exit_on_filter_vtype = false;
  bool m_exit_on_filter_region = false;
  bool m_bearing_lines = false;
  std::vector<std::pair<std::string, double>> m_bearing_ramp;  // color, from relevance
  bool m_bearing_line_shown = false;
  std::vector<ContactFlag> m_cn_flags;
  std::vector<MissionFlag> m_runx_flags;
  std::vector<MissionFlag> m_spawnx_flags;
  bool m_spawnx_posted = false;
  double m_configured_pwt = 100;
  double m_applied_pwt = -1;
  double m_report_utc = 0;  // the contact's report time carried forward to now
};
