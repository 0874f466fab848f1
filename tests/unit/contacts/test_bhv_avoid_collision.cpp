// BHV_AvoidCollision loaded as a plugin into a helm (guide ch. 38): the decision it leads to
// against a contact, its priority policy (38.5), the alert request (38.4), spawning from an
// alert and completion, contact flags, extrapolation, and what it posts.
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"

namespace {

// Ownship wants north at 2 m/s (the transit behaviors' role), weighted 100.
const std::string kTransit =
    "Behavior = BHV_ConstantHeading\n{\n name = hdg\n pwt = 100\n heading = 0\n}\n"
    "Behavior = BHV_ConstantSpeed\n{\n name = spd\n pwt = 100\n speed = 2\n}\n";

std::string avoid(const std::string& extra = "") {
  return "Behavior = BHV_AvoidCollision\n{\n name = avd_ben\n pwt = 200\n contact = ben\n" + extra +
         "}\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_head_on_contact_turns_ownship_off_the_collision_course) {
  ContactScenario s(kTransit + avoid(" pwt_grade = linear\n"), {0, 60, 180, 2});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  // Straight on would meet the contact in 15 s; the helm leaves that course for one whose
  // CPA is comfortable.
  BOOST_CHECK_SMALL(CPAEngine(s.os, s.cn).evalCPA(0, 2, 60), 1e-6);
  BOOST_CHECK_GT(std::fabs(angle180(r.decision["course"])), 20);
  BOOST_CHECK_GT(s.cpaOfDecision(r), 30);
  // Without the contact in range (beyond pwt_outer_dist, 200 m) the helm goes north.
  s.cn = {0, 400, 180, 2};
  r = s.step();
  BOOST_CHECK_EQUAL(r.decision["course"], 0);
  BOOST_CHECK_EQUAL(pwtOf(r, "avd_ben"), 0);
}

BOOST_AUTO_TEST_CASE(priority_grows_as_the_range_closes) {
  // Guide 38.5: none beyond pwt_outer_dist, all of it inside pwt_inner_dist, between them
  // ((outer - range) / (outer - inner)) x priority; quadratic and quasi grade that fraction.
  for (const auto& [grade, at125] : std::vector<std::pair<std::string, double>>{
           {"linear", 100}, {"quadratic", 50}, {"quasi", 200 * std::pow(0.5, 1.5)}}) {
    ContactScenario s(avoid(" pwt_grade = " + grade + "\n"), {0, 250, 90, 1});
    BOOST_CHECK_EQUAL(pwtOf(s.step(), "avd_ben"), 0);
    s.cn = {0, 125, 90, 1};
    BOOST_CHECK_CLOSE(pwtOf(s.step(), "avd_ben"), at125, 1e-6);
    s.cn = {0, 40, 90, 1};
    BOOST_CHECK_CLOSE(pwtOf(s.step(), "avd_ben"), 200, 1e-6);
  }
}

BOOST_AUTO_TEST_CASE(a_template_asks_the_contact_manager_for_alerts_at_helm_start) {
  const std::string tmpl =
      "Behavior = BHV_AvoidCollision\n{\n name = avdcol_\n pwt = 150\n updates = CONTACT_INFO\n"
      " templating = spawn\n contact = to-be-set\n pwt_outer_dist = 80\n completed_dist = 85\n"
      "}\n";
  PluginHelm h(tmpl, courseSpeedDomain(), "abe");
  BOOST_REQUIRE(h.problems().empty());
  const HelmIterationResult r = h.step();
  // As the original's helm posts it (m2_berta_nowhitelist).
  bool found = false;
  for (const auto& p : r.posts)
    if (p.var == "BCM_ALERT_REQUEST") {
      found = true;
      BOOST_CHECK_EQUAL(p.valueText(),
                        "id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # "
                        "contact=$[VNAME],alert_range=80, cpa_range=85");
      BOOST_CHECK_EQUAL(p.aux, "HELM_STARTUP_MSG");
    }
  BOOST_CHECK(found);
  BOOST_CHECK(postsOf(h.step(), "BCM_ALERT_REQUEST").empty());  // once

  PluginHelm quiet(findReplace(tmpl, "templating", "no_alert_request = true\n templating"),
                   courseSpeedDomain(), "abe");
  BOOST_CHECK(postsOf(quiet.step(), "BCM_ALERT_REQUEST").empty());
}

BOOST_AUTO_TEST_CASE(spawned_by_an_alert_then_completes_beyond_completed_dist) {
  const std::string tmpl =
      "Behavior = BHV_AvoidCollision\n{\n name = avdcol_\n pwt = 150\n updates = CONTACT_INFO\n"
      " templating = spawn\n contact = to-be-set\n pwt_outer_dist = 80\n pwt_inner_dist = 50\n"
      " completed_dist = 85\n endflag = CONTACT_RESOLVED = $[CONTACT]\n}\n";
  ContactScenario s(tmpl, {30, 70, 200, 2});
  s.step();
  s.helm.mail("CONTACT_INFO", "name=ben # contact=ben");
  HelmIterationResult r = s.step();
  BOOST_CHECK(lastPost(r, "IVPHELM_LIFE_EVENT", "event=spawn").find("btype=BHV_AvoidCollision") !=
              std::string::npos);
  // Only the template asks the contact manager for alerts; the spawned instance does not.
  BOOST_CHECK(postsOf(r, "BCM_ALERT_REQUEST").empty());
  r = s.step();
  BOOST_CHECK_GT(pwtOf(r, "ben") + pwtOf(r, "avdcol_ben"), 0);
  // Just beyond completed_dist it stays (the original's margin is 10 %) ...
  s.cn = {30, -85, 200, 2};
  r = s.step();
  BOOST_CHECK(lastPost(r, "CONTACT_RESOLVED").empty());
  // ... and beyond 93.5 m it completes, posts its endflag with the contact's name and leaves
  // the helm.
  s.cn = {30, -90, 200, 2};
  r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "CONTACT_RESOLVED"), "ben");
  BOOST_CHECK(lastPost(r, "IVPHELM_LIFE_EVENT", "event=death").find("BHV_AvoidCollision") !=
              std::string::npos);
  BOOST_CHECK_EQUAL(s.helm.engine().getBehaviorNames().size(), 0u);
}

BOOST_AUTO_TEST_CASE(no_contact_information_warns_or_errs) {
  ContactScenario s(avoid(), {0, 60, 180, 2});
  s.report_contact = false;
  // The first report may still be on its way (a spawn's registration) for two seconds ...
  HelmIterationResult r = s.step();
  BOOST_CHECK(lastPost(r, "BHV_WARNING").empty());
  r = s.step(1.5);
  BOOST_CHECK(lastPost(r, "BHV_WARNING").empty());
  // ... then the behavior says what it misses.
  r = s.step(0.5);
  BOOST_CHECK_EQUAL(lastPost(r, "BHV_WARNING"), "No contact info for contact: ben");
  ContactScenario strict(avoid(" on_no_contact_ok = false\n"), {0, 60, 180, 2});
  strict.report_contact = false;
  strict.step();
  r = strict.step(2);
  BOOST_CHECK_EQUAL(lastPost(r, "BHV_ERROR"), "No contact info for contact: ben");
}

BOOST_AUTO_TEST_CASE(range_and_closing_speed_bearing_line_and_contact_flags) {
  ContactScenario s(avoid(" bearing_lines = white:0, green:0.65, yellow:0.8, red:1.0\n"
                          " cnflag = @<20 ROC=$[ROC]\n cnflag = @cpa CPA_RANGE = $[RANGE]\n"),
                    {0, 24, 180, 2});
  HelmIterationResult r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "RANGE_AVD_BEN"), "24");
  BOOST_CHECK_EQUAL(lastPost(r, "CLOSING_SPD_AVD_BEN"), "4");
  // Inside pwt_inner_dist: full relevance, a red line from ownship to the contact.
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"),
                    "pts={0,0:0,24},label=abe_avd_ben,label_color=red,edge_color=red");
  // Closing below 20 m posts the rate of closure, and the closest point posts its range.
  s.cn = {3, 18, 180, 2};
  r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "ROC"), "3.95");  // 4 m/s x cos of the 9.5 degree offset
  s.cn = {3, 5, 180, 2};
  s.step();
  s.cn = {3, -5, 180, 2};
  r = s.step();
  BOOST_CHECK(!lastPost(r, "CPA_RANGE").empty());
}

BOOST_AUTO_TEST_CASE(a_contact_between_reports_is_extrapolated_then_decays) {
  ContactScenario s(avoid(" decay = 2,4\n"), {0, 100, 90, 2});
  s.step(0.25);
  s.report_contact = false;
  // 2 s later at 2 m/s east: 4 m along; after the decay window it stopped at 6 m.
  HelmIterationResult r = s.step(2);
  BOOST_CHECK_CLOSE(std::stod(lastPost(r, "RANGE_AVD_BEN")), std::hypot(4.0, 100.0), 0.1);
  r = s.step(10);
  BOOST_CHECK_CLOSE(std::stod(lastPost(r, "RANGE_AVD_BEN")), std::hypot(6.0, 100.0), 0.1);
}
