// The AvoidObstacle behavior (users guide ch. 24): steers clear of one convex obstacle,
// rating every course x speed by its closest approach to the obstacle within allowable_ttc
// (AvoidanceFunction, src/obstacles), with a priority that grows from nothing at
// pwt_outer_dist to the full pwt at pwt_inner_dist. Usually a template: it asks
// pObstacleMgr for alerts at helm start-up (OBM_ALERT_REQUEST, alert_range = pwt_outer_dist)
// and one instance is spawned per obstacle alerted; it completes beyond completed_dist or
// when the manager resolves its obstacle (OBM_RESOLVED). It draws the obstacle and its two
// buffers (min_util_cpa_dist, max_util_cpa_dist) while active.
//
// One class serves the four names the missions use (BHV_AvoidObstacleV24, V21, the plain
// BHV_AvoidObstacle and BHV_AvoidObstacleX); docs/avoid-obstacle.md says what each means here.
#pragma once

#include <optional>
#include <string>

#include "IvPBehavior.h"
#include "PolygonView.h"
#include "VarDataPair.h"
#include "VisualHints.h"
#include "XYPolygon.h"

class AvoidObstacleBehavior : public IvPBehavior {
 public:
  explicit AvoidObstacleBehavior(IvPDomain domain);

  bool setParam(std::string param, std::string value) override;
  void onSetParamComplete() override;
  void onHelmStart() override;
  IvPFunction* onRunState() override;
  void onIdleState() override;
  void onCompleteState() override;
  // Adds $[RNG] (range to the obstacle, m) and $[OID] (the obstacle's id).
  std::string expandMacros(std::string text) const override;

  enum class Grade { Linear, Quadratic, Quasi };
  // The fraction of the configured priority at `range` (1 inside `inner`, 0 beyond
  // `outer`), falling between them linearly, as its square, or as its 1.5th power.
  static double priorityFraction(double range, double inner, double outer, Grade grade);

 private:
  // A flag posted when ownship is within `range` (any range when negative).
  struct RangeFlag {
    double range = -1;
    VarDataPair pair;
  };
  bool resolved();
  void postSettingsOnce();
  void postFlagsAt(double range);
  void draw(double mid, double rim);
  void erase();
  PolygonStyle style(const std::string& kind) const;

  XYPolygon m_obstacle;
  std::string m_id;
  double m_allowable_ttc = 20;
  double m_min_util_cpa = 8;
  double m_max_util_cpa = 16;
  double m_pwt_inner = 10;
  double m_pwt_outer = 50;
  double m_completed_dist = 50;
  // Ours: the radius (m) of the turn from ownship's heading onto a candidate course (the
  // original models the turn with the helm's platform model, pmgen); 0: straight lines.
  double m_turn_radius = 5;
  Grade m_grade = Grade::Linear;
  bool m_draw_buff_min = true;
  bool m_draw_buff_max = true;
  VisualHints m_hints;
  std::vector<RangeFlag> m_rng_flags;
  std::vector<VarDataPair> m_cpa_flags;

  double m_configured_pwt = 100;
  double m_applied_pwt = -1;
  bool m_settings_posted = false;
  bool m_drawn = false;
  double m_start_time = -1;
  double m_range = -1;
  double m_prev_range = -1;
  bool m_closing = false;
};
