// BHV_AvdColregs and its V17/V19/V22 names as plugins in a helm (guide ch. 39): the mode each
// COLREGS situation puts it in and the decision that follows against a transit that wants
// to hold north at 2 m/s: head-on turns to starboard and passes port to port, the give-way
// vessel passes astern of a contact on its starboard side, the stand-on vessel holds its
// course and speed, the overtaking vessel keeps clear of the overtaken one's bow.
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"

namespace {

const std::string kTransit =
    "Behavior = BHV_ConstantHeading\n{\n name = hdg\n pwt = 100\n heading = 0\n}\n"
    "Behavior = BHV_ConstantSpeed\n{\n name = spd\n pwt = 100\n speed = 2\n}\n";

std::string colregs(const std::string& type = "BHV_AvdColregsV22", const std::string& extra = "") {
  return kTransit + "Behavior = " + type +
         "\n{\n name = col_ben\n pwt = 200\n contact = ben\n pwt_outer_dist = 120\n"
         " pwt_inner_dist = 50\n completed_dist = 150\n min_util_cpa_dist = 10\n"
         " max_util_cpa_dist = 25\n pwt_grade = linear\n" +
         extra + "}\n";
}

// Where a candidate leaves the contact at the closest approach: + starboard, - port.
double lateralAtCpa(const MotionState& os, const MotionState& cn, HelmIterationResult& r) {
  const double rad = degToRadians(r.decision["course"]);
  const double v = r.decision["speed"];
  return CPAEngine(os, cn).lateralAtCPA(std::sin(rad), std::cos(rad), std::sin(rad) * v,
                                        std::cos(rad) * v, 60);
}

}  // namespace

BOOST_AUTO_TEST_CASE(head_on_alter_to_starboard_and_pass_port_to_port) {
  ContactScenario s(colregs(), {0, 100, 180, 2});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "headon");
  BOOST_CHECK_EQUAL(lastPost(r, "COL22_AVOID_MODE"), "headon");
  const double turn = headingDelta(0, r.decision["course"]);
  BOOST_CHECK_GT(turn, 5);                         // to starboard
  BOOST_CHECK_LT(lateralAtCpa(s.os, s.cn, r), 0);  // the contact passes down the port side
  BOOST_CHECK_GE(s.cpaOfDecision(r), 10);
}

BOOST_AUTO_TEST_CASE(give_way_to_a_contact_on_the_starboard_side_by_passing_astern) {
  // The contact comes from the east, 60 m north-east, heading west across ownship's bow.
  ContactScenario s(colregs(), {60, 60, 270, 2});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "giveway:stern");
  double ahead = 0;
  BOOST_CHECK(
      !CPAEngine(s.os, s.cn).crossesBow(r.decision["course"], r.decision["speed"], 60, ahead));
  BOOST_CHECK_GE(headingDelta(0, r.decision["course"]), -5);  // no turn to port
  BOOST_CHECK_GE(s.cpaOfDecision(r), 10);
}

BOOST_AUTO_TEST_CASE(stand_on_when_the_contact_is_on_the_port_side) {
  // From the west, heading east across ownship's bow: the contact gives way, ownship holds.
  ContactScenario s(colregs(), {-60, 60, 90, 2});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "standon:port");
  BOOST_CHECK_SMALL(angle180(r.decision["course"]), 1.0);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2, 1e-6);
  // The mode holds while the range closes, even as bearings change.
  s.cn = {-20, 55, 90, 2};
  BOOST_CHECK(s.step().decided);
}

BOOST_AUTO_TEST_CASE(in_extremis_the_stand_on_vessel_acts) {
  ContactScenario s(colregs(), {-60, 60, 90, 2});
  s.step();
  // The give-way contact did nothing: now 40 m off and still on a collision course.
  s.cn = {-28, 28, 90, 2};
  HelmIterationResult r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "inextremis");
  BOOST_CHECK_GE(s.cpaOfDecision(r), 10);
}

BOOST_AUTO_TEST_CASE(overtaking_keeps_clear_of_the_slower_vessels_bow) {
  // A slow contact 40 m ahead, slightly to starboard, heading north at 0.5 m/s.
  ContactScenario s(colregs(), {5, 40, 0, 0.5});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "overtaking:port");
  BOOST_CHECK_GE(s.cpaOfDecision(r), 10);
  double ahead = 0;
  const bool bow =
      CPAEngine(s.os, s.cn).crossesBow(r.decision["course"], r.decision["speed"], 60, ahead);
  BOOST_CHECK(!bow || ahead >= 25);
}

BOOST_AUTO_TEST_CASE(being_overtaken_stands_on) {
  ContactScenario s(colregs(), {-15, -80, 0, 4});
  s.os = {0, 0, 0, 1};
  HelmIterationResult r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "standon:stern");
}

BOOST_AUTO_TEST_CASE(vessels_already_passing_port_to_port_avoid_by_cpa) {
  // The contact is ahead to port on a reciprocal course 30 m off: no rule applies.
  ContactScenario s(colregs(), {-30, 100, 180, 2});
  HelmIterationResult r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "cpa");
  // Beyond pwt_outer_dist: mode none, no function.
  s.cn = {-30, 130, 180, 2};
  r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE"), "none");
  BOOST_CHECK_EQUAL(pwtOf(r, "col_ben"), 0);
}

BOOST_AUTO_TEST_CASE(the_mode_is_released_once_the_range_opens) {
  ContactScenario s(colregs(), {0, 100, 180, 2});
  BOOST_CHECK_EQUAL(lastPost(s.step(), "COLREGS_AVOID_MODE"), "headon");
  s.cn = {-15, -30, 180, 2};  // passed, opening
  BOOST_CHECK_EQUAL(lastPost(s.step(), "COLREGS_AVOID_MODE"), "cpa");
}

BOOST_AUTO_TEST_CASE(every_name_loads_and_v22_posts_its_summaries) {
  for (const char* type :
       {"BHV_AvdColregs", "BHV_AvdColregsV17", "BHV_AvdColregsV19", "BHV_AvdColregsV22"}) {
    ContactScenario s(colregs(type, " post_per_contact_info = true\n"), {0, 100, 180, 2});
    const HelmIterationResult r = s.step();
    BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_MODE_BEN"), "headon");
    BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_SUMMARY_BEN"), "mode=headon:none");
    BOOST_CHECK_EQUAL(lastPost(r, "AVDCOL_RANGE_BEN"), "100");
    BOOST_CHECK_EQUAL(lastPost(r, "COLREGS_AVOID_IX_BEN"), "60");
    BOOST_CHECK_EQUAL(!lastPost(r, "COL22_AVOID_MODE_BEN").empty(),
                      std::string(type) == "BHV_AvdColregsV22");
  }
}

BOOST_AUTO_TEST_CASE(the_berta_behavior_block_configures_and_posts_its_flags) {
  // m2_berta's meta_vehicle.bhv block (its macros expanded, its commented-out match_group
  // given), as a template spawned by an alert.
  const std::string block =
      "Behavior = BHV_AvdColregsV22\n{\n name = avdcol_\n pwt = 150\n condition = AVOID = true\n"
      " updates = CONTACT_INFO\n templating = spawn\n"
      " spawnxflag = INFO=os=$[OWNSHIP],range=$[RANGE],contact=$[CONTACT],"
      "cn_os_rel_bng=$[CN_OS_REL_BNG],os_cn_rel_bng=$[OS_CN_REL_BNG]\n"
      " contact = to-be-set\n on_no_contact_ok = true\n extrapolate = true\n decay = 30,60\n"
      " runxflag = STATUS={\"TargetId\":\"$[CN_NAME]\", \"Priority\":\"$[APWT]\", "
      "\"Mode\":\"$[FULL_MODE]\", \"ModeId\":\"$[MODE_ID]\"}\n"
      " can_disable = true\n exit_on_filter_group = true\n post_per_contact_info = true\n"
      " use_refinery = true\n pwt_outer_dist = 80\n pwt_inner_dist = 50\n completed_dist = 85\n"
      " min_util_cpa_dist = 10\n max_util_cpa_dist = 18\n pwt_grade = linear\n"
      " bearing_line_config = white:0, green:0.65, yellow:0.8, red:1.0\n"
      " match_group = blue\n}\n";
  ContactScenario s(block, {0, 70, 180, 2});
  s.helm.mail("AVOID", "true");
  HelmIterationResult r = s.step();
  // The behavior's own filter goes with its alert request.
  BOOST_CHECK_EQUAL(lastPost(r, "BCM_ALERT_REQUEST"),
                    "id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # "
                    "contact=$[VNAME],alert_range=80, cpa_range=85, match_group=blue");
  s.helm.mail("CONTACT_INFO", "name=ben # contact=ben");
  r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "INFO"),
                    "os=abe,range=70,contact=ben,cn_os_rel_bng=0,os_cn_rel_bng=0");
  BOOST_CHECK_EQUAL(lastPost(r, "STATUS"),
                    "{\"TargetId\":\"ben\", \"Priority\":\"50\", \"Mode\":\"headon:none\", "
                    "\"ModeId\":\"60\"}");
  // The contact's group changes to one its filter does not match: with exit_on_filter_group
  // the behavior leaves (guide 15.2.4).
  s.group = "red";
  r = s.step();
  BOOST_CHECK(lastPost(r, "IVPHELM_LIFE_EVENT", "event=death").find("BHV_AvdColregsV22") !=
              std::string::npos);
}
