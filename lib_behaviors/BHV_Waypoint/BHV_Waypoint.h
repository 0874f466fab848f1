// Drives through a list of waypoints (guide ch. 23): capture and slip radii, capture
// line, order and repeats, track-line following with lead and lead_damper, status posts,
// flags with macros, leg-by-leg efficiency reports, and a course x speed function from two
// coupled ZAIC_PEAKs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "CruiseSpeed.h"
#include "IvPBehavior.h"
#include "LegEfficiency.h"
#include "VarDataPair.h"
#include "VisualHints.h"
#include "WaypointEngine.h"
#include "XYPoint.h"

class BHV_Waypoint : public IvPBehavior {
 public:
  explicit BHV_Waypoint(IvPDomain domain);
  bool setParam(std::string param, std::string value) override;
  IvPFunction* onRunState() override;
  void onIdleState() override;
  void onCompleteState() override;
  // Adds the original's macros, in $[..] and $(..) forms: SPEED (the `speed` parameter,
  // not the alternative), OSX, OSY (ownship), X, Y and PX, PY (the waypoint just reached;
  // before any, the first one), NX, NY (the waypoint now headed for; after the last, the
  // last).
  std::string expandMacros(std::string text) const override;

 private:
  bool setPoints(const std::string& param, const std::string& value);
  void startRoute(double osx, double osy);
  void postStatus(double osx, double osy);
  void postViewPoints(bool active, const XYPoint& steer = XYPoint());
  IvPFunction* buildFunction(double osx, double osy, const XYPoint& steer);
  std::string suffixed(const std::string& var) const;
  void postEfficiency(const LegEfficiency::Report& r);

  WaypointEngine m_engine;
  CruiseSpeed m_speed;
  double m_lead = -1;
  double m_lead_damper = -1;
  bool m_lead_to_start = false;
  double m_crs_spd_ratio = 50;
  std::string m_post_suffix;
  std::string m_status_var = "WPT_STAT";
  std::string m_index_var = "WPT_INDEX";
  std::string m_dist_to_prev_var;  // wpt_dist_to_prev: ownship to the leg's start, each run
  std::string m_dist_to_next_var;  // wpt_dist_to_next: ownship to the waypoint headed for
  std::vector<VarDataPair> m_wpt_flags;
  std::vector<VarDataPair> m_cycle_flags;
  VisualHints m_hints;

  bool m_wptflag_on_start = false;
  bool m_measure_efficiency = false;  // efficiency_measure = all
  LegEfficiency m_efficiency;

  // spawnx_flag: posted once, when first run or idle, with ownship's position as $[OSX]
  // $[OSY] (the Bo-Alpha and Berta missions' return point is where the vehicle started).
  std::vector<VarDataPair> m_spawnx_flags;
  bool m_spawnx_posted = false;
  void postSpawnxFlags();

  bool m_first_run = true;
  double m_osx = 0;
  double m_osy = 0;
  // Odometry since the last arrival (WPT_ODO); no last position while not running.
  double m_odo = 0;
  std::optional<XYPoint> m_odo_from;
  XYPoint m_reached;  // $[X] $[Y] $[PX] $[PY]
  XYPoint m_next;     // $[NX] $[NY]
};
