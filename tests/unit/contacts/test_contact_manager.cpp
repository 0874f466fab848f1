// pContactMgrV20's logic (guide ch. 49): alerts on range and CPA range with their on and off
// postings, the CONTACTS_* summaries, closest-contact reports, retirement, custom range
// reports, disabling and early warnings. The Berta cases replay what the original did in
// ../shared/fixtures/logs/m2_berta_nowhitelist (abe's log).
#include <algorithm>
#include <boost/test/unit_test.hpp>

#include "ContactManager.h"
#include "MOOSGeodesy.h"

namespace {

std::vector<std::string> values(const Postings& posts, const std::string& var) {
  std::vector<std::string> out;
  for (const auto& p : posts)
    if (p.var == var) out.push_back(p.is_double ? std::to_string(p.dval) : p.sval);
  return out;
}

bool has(const Postings& posts, const std::string& var) { return !values(posts, var).empty(); }

std::string report(const std::string& name, double x, double y, double hdg, double spd, double time,
                   const std::string& extra = "") {
  return "NAME=" + name + ",X=" + std::to_string(x) + ",Y=" + std::to_string(y) +
         ",SPD=" + std::to_string(spd) + ",HDG=" + std::to_string(hdg) +
         ",TYPE=kayak,TIME=" + std::to_string(time) + extra;
}

// abe at the origin heading north, with Berta's alert configuration and the helm's request.
ContactManager bertaManager() {
  ContactManager m("abe");
  m.settings().alert_verbose = true;
  m.settings().decay.set("30,60");
  std::string error;
  BOOST_REQUIRE(m.addAlertConfig(
      "id=avdcol_, var=CONTACT_INFO, val=\"name=$[VNAME] # contact=$[VNAME]\"", error));
  BOOST_REQUIRE(m.addAlertConfig("id=avdcol_, alert_range=15, cpa_range=5", error));
  BOOST_REQUIRE(m.handleAlertRequest(
      "id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # contact=$[VNAME],alert_range=80, "
      "cpa_range=85",
      "pHelmIvP", error));
  m.handleNav("NAV_X", 0);
  m.handleNav("NAV_Y", 0);
  m.handleNav("NAV_HEADING", 0);
  m.handleNav("NAV_SPEED", 2);
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_closing_contact_inside_the_cpa_range_is_alerted_by_its_cpa) {
  ContactManager m = bertaManager();
  // ben 84.5 m north-east-ish, heading for ownship's track: inside 85 m, CPA well inside 80.
  BOOST_REQUIRE(m.handleNodeReport(report("ben", 30, 79, 200, 2, 100), 100));
  const Postings first = m.iterate(100);
  BOOST_CHECK_EQUAL(values(first, "ALERT_VERBOSE")[0], "new_contact=ben");
  // Two on-postings, the mission file's (white space removed) first, as the original.
  const auto info = values(first, "CONTACT_INFO");
  BOOST_REQUIRE_EQUAL(info.size(), 2u);
  BOOST_CHECK_EQUAL(info[0], "name=ben#contact=ben");
  BOOST_CHECK_EQUAL(info[1], "name=ben # contact=ben");
  const std::string verbose = values(first, "ALERT_VERBOSE")[1];
  BOOST_CHECK(verbose.rfind("contact=ben,alert_id=avdcol_,off-->alerted,alert_range=80,"
                            "alert_range_cpa=85,range_actual=84.5,range_cpa=",
                            0) == 0);
  BOOST_CHECK_EQUAL(values(first, "CONTACTS_ALERTED")[0], "(ben,avdcol_)");
  BOOST_CHECK_EQUAL(values(first, "CONTACTS_COUNT")[0], std::to_string(1.0));
  BOOST_CHECK_EQUAL(values(first, "CONTACTS_LIST")[0], "ben");
  BOOST_CHECK_EQUAL(values(first, "CONTACT_CLOSEST")[0], "ben");
  BOOST_CHECK_EQUAL(m.contacts().at("ben").alerts_total, 1u);

  // Still in alert: nothing new is posted.
  m.handleNodeReport(report("ben", 28, 70, 200, 2, 101), 101);
  const Postings second = m.iterate(101);
  BOOST_CHECK(!has(second, "CONTACT_INFO"));
  BOOST_CHECK(!has(second, "CONTACTS_ALERTED"));
}

BOOST_AUTO_TEST_CASE(a_contact_outside_the_cpa_range_or_passing_wide_is_not_alerted) {
  ContactManager m = bertaManager();
  // 90 m away heading straight at ownship: beyond the 85 m CPA range.
  m.handleNodeReport(report("ben", 0, 90, 180, 2, 10), 10);
  BOOST_CHECK(!has(m.iterate(10), "CONTACT_INFO"));
  // 84 m away but heading away: its CPA is its range.
  m.handleNodeReport(report("ben", 0, 84, 0, 2, 11), 11);
  BOOST_CHECK(!has(m.iterate(11), "CONTACT_INFO"));
  // Alerts are judged on the reported position: 10 s after a report 90 m out the contact
  // may have closed to 70 m, but without a report saying so there is no alert.
  m.handleNodeReport(report("ben", 0, 90, 180, 2, 11.5), 11.5);
  m.iterate(11.5);
  BOOST_CHECK(!has(m.iterate(21.5), "CONTACT_INFO"));
  BOOST_CHECK_CLOSE(m.contacts().at("ben").range_ext, 70, 1e-6);
  // Inside the alert range itself, whatever its heading.
  m.handleNodeReport(report("ben", 0, 79, 0, 2, 12), 12);
  BOOST_CHECK_EQUAL(values(m.iterate(12), "CONTACT_INFO").size(), 2u);
}

BOOST_AUTO_TEST_CASE(the_alert_goes_off_when_neither_criterion_holds_and_comes_back) {
  ContactManager m = bertaManager();
  m.handleNodeReport(report("ben", 0, 50, 180, 2, 1), 1);
  BOOST_CHECK(has(m.iterate(1), "CONTACT_INFO"));
  // Passed and opening at 80.9 m, as in the original's log: off, though inside 85 m.
  m.handleNodeReport(report("ben", 0, -80.9, 180, 2, 2), 2);
  const Postings off = m.iterate(2);
  BOOST_CHECK(!has(off, "CONTACT_INFO"));
  BOOST_CHECK_EQUAL(values(off, "ALERT_VERBOSE")[0],
                    "contact=ben,alert_id=avdcol_,alerted-->off,alert_range=80,"
                    "alert_range_cpa=85,range_actual=80.9");
  BOOST_CHECK_EQUAL(values(off, "CONTACTS_ALERTED")[0], "");
  BOOST_CHECK_EQUAL(values(off, "CONTACTS_COUNT")[0], std::to_string(0.0));
  // Closing again: a second alert, which the helm turns into a second behavior.
  m.handleNodeReport(report("ben", 0, -60, 0, 3, 3), 3);
  BOOST_CHECK(has(m.iterate(3), "CONTACT_INFO"));
  BOOST_CHECK_EQUAL(m.contacts().at("ben").alerts_total, 2u);
}

BOOST_AUTO_TEST_CASE(off_flags_filters_and_holding_for_the_helm) {
  ContactManager m("abe");
  std::string error;
  BOOST_REQUIRE(m.addAlertConfig(
      "id=K8, on_flag=SAY_MOOS=alarm $[VNAME], off_flag=SAY_MOOS=ok, alert_range=20, "
      "match_type=kayak",
      error));
  m.settings().hold_alerts_for_helm = true;
  m.handleNodeReport(report("gus", 10, 0, 0, 0, 5), 5);
  m.handleNodeReport("NAME=sal,X=5,Y=0,SPD=0,HDG=0,TYPE=ship,TIME=5", 5);
  BOOST_CHECK(!has(m.iterate(5), "SAY_MOOS"));  // no helm yet
  m.noteHelmHeard();
  std::vector<std::string> events;
  const Postings on = m.iterate(6, &events);
  BOOST_REQUIRE_EQUAL(values(on, "SAY_MOOS").size(), 1u);  // the ship does not match
  // Mission-file alert lines lose their white space.
  BOOST_CHECK_EQUAL(values(on, "SAY_MOOS")[0], "alarmgus");
  BOOST_REQUIRE_EQUAL(events.size(), 1u);
  BOOST_CHECK_EQUAL(events[0], "SAY_MOOS=alarmgus");
  BOOST_CHECK_EQUAL(m.unalertedList(), "(sal,K8)");
  m.handleNodeReport(report("gus", 30, 0, 0, 0, 7), 7);
  BOOST_CHECK_EQUAL(values(m.iterate(7), "SAY_MOOS")[0], "ok");
}

BOOST_AUTO_TEST_CASE(own_reports_and_globally_filtered_contacts_are_not_contacts) {
  ContactManager m("abe");
  m.settings().filter.setParam("ignore_name", "henry");
  BOOST_CHECK(m.handleNodeReport(report("abe", 1, 1, 0, 0, 1), 1));
  BOOST_CHECK(m.handleNodeReport(report("henry", 1, 1, 0, 0, 1), 1));
  BOOST_CHECK(!m.handleNodeReport("garbage", 1));
  m.iterate(1);
  BOOST_CHECK(m.contacts().empty());
}

BOOST_AUTO_TEST_CASE(closest_contact_and_all_ranges) {
  ContactManager m("abe");
  m.settings().post_closest_range = true;
  m.settings().post_all_ranges = true;
  m.handleNodeReport(report("far", 0, 112.08, 0, 0, 10), 10);
  m.handleNodeReport(report("near", 48.32, 0, 0, 0, 10), 10);
  Postings p = m.iterate(10.5);
  BOOST_CHECK_EQUAL(values(p, "CONTACT_CLOSEST")[0], "near");
  BOOST_CHECK_EQUAL(values(p, "CONTACT_CLOSEST_TIME")[0], std::to_string(10.5));
  BOOST_CHECK_EQUAL(values(p, "CONTACT_CLOSEST_RANGE")[0], std::to_string(48.0));
  BOOST_CHECK_EQUAL(values(p, "CONTACT_RANGES")[0], "48.32,112.08");
  BOOST_CHECK_EQUAL(values(p, "CONTACTS_RECAP")[0],
                    "vname=far,range=112.08,age=0.5 # vname=near,range=48.32,age=0.5");
  // Nothing changed: only the recap, and that not before a second has passed.
  p = m.iterate(10.7);
  for (const auto& post : p) BOOST_ERROR(post.var + " posted again");
  p = m.iterate(11.6);
  BOOST_CHECK_EQUAL(p.size(), 1u);
  BOOST_CHECK_EQUAL(p[0].var, "CONTACTS_RECAP");
}

BOOST_AUTO_TEST_CASE(stale_and_far_contacts_retire) {
  ContactManager m("abe");
  m.settings().contact_max_age = 35;
  m.settings().reject_range = 500;
  m.settings().max_retired_history = 1;
  m.handleNodeReport(report("old", 10, 0, 0, 0, 0), 0);
  m.handleNodeReport(report("away", 400, 0, 90, 10, 0), 0);
  m.iterate(1);
  BOOST_CHECK_EQUAL(m.contacts().size(), 2u);
  // "away" drifts past 500 m at 10 m/s (no report), and "old" goes stale.
  m.settings().decay.set("100,100");
  const Postings p = m.iterate(36);
  BOOST_CHECK(m.contacts().empty());
  BOOST_CHECK_EQUAL(values(p, "CONTACTS_RETIRED")[0], "away,old");
  BOOST_CHECK_EQUAL(values(p, "CONTACTS_LIST")[0], "");
  BOOST_CHECK_EQUAL(m.retired().size(), 1u);  // trimmed after posting
  // Too far on arrival: not taken.
  m.handleNodeReport(report("distant", 900, 0, 0, 0, 40), 40);
  m.iterate(40);
  BOOST_CHECK(m.contacts().empty());
}

BOOST_AUTO_TEST_CASE(culling_keeps_the_nearest_when_there_are_too_many) {
  ContactManager m("abe");
  m.settings().max_contacts = 2;
  for (int i = 1; i <= 4; ++i)
    m.handleNodeReport(report("c" + std::to_string(i), 10.0 * i, 0, 0, 0, 1), 1);
  m.iterate(1);
  BOOST_REQUIRE_EQUAL(m.contacts().size(), 2u);
  BOOST_CHECK(m.contacts().count("c1") && m.contacts().count("c2"));
}

BOOST_AUTO_TEST_CASE(custom_range_reports_post_on_change_until_they_expire) {
  ContactManager m("abe");
  std::string error;
  BOOST_REQUIRE(m.handleReportRequest("var=CONTACTS_050, range=50", 0, error));
  BOOST_CHECK(!m.handleReportRequest("range=50", 0, error));
  m.handleNodeReport(report("vid_0027", 20, 0, 0, 0, 0), 0);
  m.handleNodeReport(report("vid_0197", 80, 0, 0, 0, 0), 0);
  BOOST_CHECK_EQUAL(values(m.iterate(1), "CONTACTS_050")[0], "vid_0027");
  BOOST_CHECK(!has(m.iterate(2), "CONTACTS_050"));
  m.handleNodeReport(report("vid_0197", 30, 0, 0, 0, 3), 3);
  BOOST_CHECK_EQUAL(values(m.iterate(3), "CONTACTS_050")[0], "vid_0027,vid_0197");
  BOOST_REQUIRE(m.handleReportRequest("var=CONTACTS_050, range=50, refresh=true", 4, error));
  BOOST_CHECK(has(m.iterate(4), "CONTACTS_050"));
  // range_report_timeout (10 s) after the latest request it is dropped.
  m.iterate(15);
  BOOST_CHECK(m.rangeReports().empty());
}

BOOST_AUTO_TEST_CASE(disabling_and_enabling_contacts) {
  ContactManager m("abe");
  m.settings().disable_var = "XYZ_DISABLE_TARGET";
  auto flag = MissionFlag::parse(
      "ABLE=$[RECENT_DISABLE]/$[RECENT_ENABLE]/$[TOTAL_DISABLED]/$[ALL_DISABLED]");
  m.settings().able_flags.push_back(*flag);
  m.handleDisable("ID345");
  Postings p = m.iterate(1);
  BOOST_CHECK_EQUAL(values(p, "BHV_ABLE_FILTER")[0], "action=disable, contact=ID345");
  BOOST_CHECK_EQUAL(values(p, "ABLE")[0], "ID345/none/1/ID345");
  m.handleEnable("ID345");
  p = m.iterate(2);
  BOOST_CHECK_EQUAL(values(p, "BHV_ABLE_FILTER")[0], "action=enable, contact=ID345");
  BOOST_CHECK_EQUAL(values(p, "ABLE")[0], "ID345/ID345/0/none");
  // The helm's own form passes through unchanged.
  m.handleDisable("action=disable, contact=ID345, bhv_type=AvoidCollision");
  BOOST_CHECK_EQUAL(values(m.iterate(3), "BHV_ABLE_FILTER")[0],
                    "action=disable, contact=ID345, bhv_type=AvoidCollision");
}

BOOST_AUTO_TEST_CASE(early_warning_before_the_alert_range_and_its_cease) {
  ContactManager m("abe");
  std::string error;
  BOOST_REQUIRE(m.addAlertConfig("id=avd, on_flag=A=1, alert_range=40", error));
  m.settings().early_warning_time = 10;
  m.settings().early_warning_flags.push_back(*MissionFlag::parse("WARN=$[CONTACT] at $[RNG]"));
  m.settings().cease_warning_flags.push_back(*MissionFlag::parse("ENCOUNTER_CPA=$[CPA]"));
  // Closing at 2 m/s from 70 m: 15 s from the alert range, no warning yet.
  m.handleNodeReport(report("gus", 0, 70, 180, 2, 0), 0);
  BOOST_CHECK(!has(m.iterate(0), "WARN"));
  // At 58 m, 9 s out: warned.
  m.handleNodeReport(report("gus", 0, 58, 180, 2, 6), 6);
  BOOST_CHECK_EQUAL(values(m.iterate(6), "WARN")[0], "gus at 58");
  m.handleNodeReport(report("gus", 3, 0, 180, 2, 35), 35);
  BOOST_CHECK(!has(m.iterate(35), "ENCOUNTER_CPA"));
  // Opened beyond 1.05 x 58 m: ceased, with the closest range seen.
  m.handleNodeReport(report("gus", 3, -61, 180, 2, 65), 65);
  BOOST_CHECK_EQUAL(values(m.iterate(65), "ENCOUNTER_CPA")[0], std::to_string(3.0));
}

BOOST_AUTO_TEST_CASE(display_radii_follow_ownship_and_bcm_display_radii) {
  ContactManager m = bertaManager();
  m.settings().display_radii = true;
  Postings p = m.iterate(1);
  BOOST_REQUIRE(has(p, "VIEW_CIRCLE"));
  BOOST_CHECK_EQUAL(values(p, "VIEW_CIRCLE")[0],
                    "x=0,y=0,radius=85,label=alert_abe,edge_color=gray70,time=1,duration=3,"
                    "vertex_size=0,edge_size=1");
  m.handleDisplayRadii("off");
  BOOST_CHECK(!has(m.iterate(2), "VIEW_CIRCLE"));
  m.handleDisplayRadii("toggle");
  BOOST_CHECK(has(m.iterate(3), "VIEW_CIRCLE"));
}

BOOST_AUTO_TEST_CASE(positions_from_latitude_and_longitude) {
  CMOOSGeodesy geo;
  BOOST_REQUIRE(geo.Initialise(43.8253, -70.3304));
  ContactManager m("abe");
  m.setGeodesy(&geo);
  m.settings().coord_policy = CoordPolicy::ForceLatLon;
  // X/Y say 500 m east, but LAT/LON are the origin: forced, the contact is at (0,0).
  m.handleNodeReport("NAME=ben,X=500,Y=0,LAT=43.8253,LON=-70.3304,SPD=0,HDG=0,TIME=1", 1);
  m.iterate(1);
  BOOST_CHECK_SMALL(m.contacts().at("ben").range, 0.01);
}
