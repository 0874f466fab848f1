// What pContactMgrV20 (and pBasicContactMgr) are configured with besides their alerts
// (users guide 49.11, Listing 49.68). The app's parameter table binds to these fields; the
// defaults are the documented ones (docs/pcontactmgrv20.md lists where the guide disagrees
// with itself).
#pragma once

#include <string>
#include <vector>

#include "ContactRecord.h"
#include "DecayWindow.h"
#include "ExclusionFilter.h"
#include "MissionFlag.h"

struct ContactManagerSettings {
  DecayWindow decay;                // extrapolation of contacts between reports
  double contact_max_age = 600;     // s since the last report before a contact retires
  double reject_range = 2000;       // m; < 0 means "off"
  unsigned int max_contacts = 500;  // beyond this, contacts are culled
  unsigned int max_retired_history = 5;
  double recap_interval = 1;  // s between CONTACTS_RECAP posts; < 0 means "off"
  double range_report_timeout = 10;
  unsigned int range_report_maxsize = 20;

  bool post_closest_range = false;
  bool post_all_ranges = false;
  bool post_closest_relbng = false;

  bool display_radii = false;
  std::string display_radii_id;  // "" = the first alert
  std::string alert_range_color = "gray70";
  std::string cpa_range_color = "gray30";

  bool alert_verbose = false;
  CoordPolicy coord_policy = CoordPolicy::Verbatim;
  std::string ownship_group;
  std::string ownship_type;
  ExclusionFilter filter;  // applies to every contact before any alert's own filter

  std::string disable_var;
  std::string enable_var;
  std::vector<MissionFlag> able_flags;
  std::vector<MissionFlag> disable_flags;
  std::vector<MissionFlag> enable_flags;

  double early_warning_time = -1;  // s; < 0 means off
  std::vector<MissionFlag> early_warning_flags;
  std::vector<MissionFlag> cease_warning_flags;
  bool early_warning_radii = false;
  std::string ewarn_radii_color = "yellow";

  // No alert is judged until the helm has been heard from (IVPHELM_STATE), so the first
  // alerts are not posted before the helm listens for them.
  bool hold_alerts_for_helm = false;
};
