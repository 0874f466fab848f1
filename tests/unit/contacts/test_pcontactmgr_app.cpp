// pContactMgrV20 and pBasicContactMgr through InProcessComms: m2_berta's block, the helm's
// alert request, a contact closing into alert (CONTACT_INFO from both flags, ALERT_VERBOSE,
// CONTACTS_*), the appcast of Listing 49.66's layout, and bad lines named.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "MBUtils.h"
#include "MissionFile.h"
#include "PContactMgr.h"

using moos::test::appcastText;
using moos::test::contains;
using moos::test::postedValues;

namespace {

// m2_berta's pContactMgrV20 block (plugs expanded).
const char* kBerta =
    "  AppTick = 2\n  CommsTick = 2\n  decay = 30,60\n  app_logging = true\n"
    "  alert_verbose = true\n  contact_local_coords = force_lat_lon\n  contact_max_age = 35\n"
    "  display_radii = true\n  display_radii_id = avd\n  alert_range_color = gray70\n"
    "  cpa_range_color = gray30\n"
    "  alert = id=avdcol_, var=CONTACT_INFO, val=\"name=$[VNAME] # contact=$[VNAME]\"\n"
    "  alert = id=avdcol_, alert_range=15, cpa_range=5\n"
    "  disable_var = XYZ_DISABLE_TARGET\n  enable_var  = XYZ_REENABLE_TARGET\n"
    "  post_closest_range = true\n  hold_alerts_for_helm = true\n";

const char* kOrigin = "LatOrigin = 43.825300\nLongOrigin = -70.330400\n";

struct Run {
  PContactMgr app;
  InProcessComms comms{"pContactMgrV20", "abe"};
  explicit Run(const std::string& block, const std::string& program = "pContactMgrV20")
      : app(program) {
    BOOST_REQUIRE(app.StartUp(
        program,
        MissionFile::fromString(findReplace(moos::test::blockMission(program, block, kOrigin),
                                            "Community = alpha", "Community = abe"),
                                "m.moos"),
        comms));
    comms.Connect();
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(berta_block_alerts_the_helm_about_a_closing_contact) {
  Run r(kBerta);
  BOOST_TEST(r.app.GetAppCast().getConfigWarningCount() == 0u, appcastText(r.app));
  for (const char* v :
       {"NODE_REPORT", "NAV_X", "BCM_ALERT_REQUEST", "BCM_REPORT_REQUEST", "BCM_DISPLAY_RADII",
        "IVPHELM_STATE", "XYZ_DISABLE_TARGET", "XYZ_REENABLE_TARGET"})
    BOOST_TEST(r.comms.Subscriptions().has(v), v);
  r.comms.Deliver("BCM_ALERT_REQUEST",
                  "id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # contact=$[VNAME],"
                  "alert_range=80, cpa_range=85",
                  "pHelmIvP");
  for (const char* v : {"NAV_X", "NAV_Y", "NAV_HEADING"}) r.comms.Deliver(v, 0.0);
  r.comms.Deliver("NAV_SPEED", 2.0);
  // force_lat_lon: the position comes from LAT/LON (these are 60 m north of the origin),
  // not the report's X/Y.
  r.comms.Deliver("NODE_REPORT",
                  "NAME=ben,X=999,Y=999,LAT=43.82584,LON=-70.3304,SPD=2,HDG=180,TYPE=kayak");
  r.app.Step();
  // Held until the helm is heard from.
  BOOST_TEST(postedValues(r.comms, "CONTACT_INFO").empty());
  BOOST_TEST(postedValues(r.comms, "ALERT_VERBOSE")[0] == "new_contact=ben");
  r.comms.Deliver("IVPHELM_STATE", "PARK", "pHelmIvP");
  r.app.Step();
  const auto info = postedValues(r.comms, "CONTACT_INFO");
  BOOST_REQUIRE_EQUAL(info.size(), 2u);
  BOOST_TEST(info[0] == "name=ben#contact=ben");
  BOOST_TEST(info[1] == "name=ben # contact=ben");
  BOOST_TEST(postedValues(r.comms, "CONTACTS_ALERTED").back() == "(ben,avdcol_)");
  BOOST_TEST(!postedValues(r.comms, "CONTACT_CLOSEST_RANGE").empty());
  // display_radii_id names no alert here, so no circle (the Berta original: the same).
  const std::string cast = appcastText(r.app);
  BOOST_TEST(contains(cast, "X/Y from Lat/Lon:    true"), cast);
  BOOST_TEST(contains(cast, "Contact Max Age:   35"), cast);
  BOOST_TEST(contains(cast, "BCM_ALERT_REQUESTs: 1"), cast);
  BOOST_TEST(contains(cast, "1 ID: avdcol_"), cast);
  BOOST_TEST(contains(cast, "  Alert Ranges: 80/85"), cast);
  BOOST_TEST(contains(cast, "  Source: pHelmIvP"), cast);
  BOOST_TEST(contains(cast, "  Alerted: (ben,avdcol_)"), cast);
  BOOST_TEST(contains(cast, "ben      60"), cast);
  BOOST_TEST(contains(cast, "CONTACT_INFO=name=ben # contact=ben"), cast);  // an event
  // Disabling the contact reaches the helm.
  r.comms.Deliver("XYZ_DISABLE_TARGET", "ben");
  r.app.Step();
  BOOST_TEST(postedValues(r.comms, "BHV_ABLE_FILTER")[0] == "action=disable, contact=ben");
}

BOOST_AUTO_TEST_CASE(the_older_name_runs_the_same_manager_with_default_ranges) {
  Run r(
      "  alert = id=avd, var=SAY, val=\"alert $[VNAME]\"\n  default_alert_range = 30\n"
      "  contacts_recap_interval = off\n",
      "pBasicContactMgr");
  BOOST_TEST(r.app.GetAppCast().getConfigWarningCount() == 0u, appcastText(r.app));
  for (const char* v : {"NAV_X", "NAV_Y", "NAV_HEADING", "NAV_SPEED"}) r.comms.Deliver(v, 0.0);
  r.comms.Deliver("NODE_REPORT", "NAME=cal,X=20,Y=0,SPD=0,HDG=0");
  r.app.Step();
  BOOST_TEST(postedValues(r.comms, "SAY") == std::vector<std::string>{"alertcal"});
  BOOST_TEST(postedValues(r.comms, "CONTACTS_RECAP").empty());
}

BOOST_AUTO_TEST_CASE(bad_lines_and_requests_are_named) {
  Run r("  alert = on_flag=X=1\n  contact_local_coords = sideways\n  max_retired_history = 99\n");
  const std::string cast = appcastText(r.app);
  BOOST_TEST(r.app.GetAppCast().getConfigWarningCount() == 3u, cast);
  BOOST_TEST(contains(cast, "alert without an id"), cast);
  r.comms.Deliver("BCM_ALERT_REQUEST", "id=k, alert_range=x", "pHelmIvP");
  r.comms.Deliver("BCM_REPORT_REQUEST", "range=50");
  r.comms.Deliver("NODE_REPORT", "no name here");
  r.app.Step();
  BOOST_TEST(r.app.GetAppCast().getRunWarningCount() == 3u, appcastText(r.app));
}
