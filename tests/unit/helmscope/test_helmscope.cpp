// uHelmScope's screens from what the helm posts: the original's first IVPHELM_SUMMARY of
// the Alpha mission (../shared/spec/original-samples/IVPHELM_SUMMARY.txt, the value itself
// below), journal posts after it, scoped variables, behavior posts, and the keys.
#include <boost/test/unit_test.hpp>

#include "HelmScope.h"
#include "HelmScopeReport.h"
#include "TextContains.h"

using moos::test::contains;

namespace {

const char* const kFirstSummary =
    "iter=1,utc_time=17979051096.17,ofnum=1,total_pcs_formed=30,total_pcs_cached=0,warnings=0,"
    "solve_time=0.00,create_time=0.00,max_create_time=0.00,max_solve_time=0.00,max_loop_time=0.00,"
    "loop_time=0.00,var=speed:1.2,var=course:109,halted=false,active_goal=true,modes=none,"
    "running_bhvs=none,active_bhvs=waypt_survey$17979051096.17$100.00000$30$0.00000$0/0$1$$,"
    "disabled_bhvs=none,idle_bhvs=waypt_return$17979051096.17$0/0:const_speed$17979051096.17$0/0,"
    "completed_bhvs=none,ivpdomain=\"speed,0,4,41:course,0,359,360\",halt_msg=none";

CMOOSMsg stringMsg(const std::string& var, const std::string& value, double time = 100,
                   const std::string& src = "pHelmIvP", const std::string& aux = "") {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(src);
  m.SetSourceAux(aux);
  m.m_sOriginatingCommunity = "alpha";
  return m;
}

HelmScopeFrame frame(double utc = 17979051106.17) { return {"alpha", utc}; }

}  // namespace

BOOST_AUTO_TEST_CASE(the_summary_journal_keeps_every_fields_last_value) {
  HelmSummaryState s;
  s.apply(kFirstSummary);
  BOOST_TEST(s.iteration() == 1);
  BOOST_TEST(s.field("ivpdomain") == "\"speed,0,4,41:course,0,359,360\"");
  BOOST_REQUIRE(s.decision().size() == 2u);
  BOOST_TEST(s.decision()[1].second == "109");
  BOOST_REQUIRE(s.behaviors("idle").size() == 2u);
  BOOST_TEST(s.behaviors("idle")[1].name == "const_speed");
  BOOST_TEST(s.behaviors("idle")[1].updates == "0/0");
  BOOST_TEST(s.behaviors("active")[0].pieces == "30");
  BOOST_TEST(s.modes().empty());
  s.apply(
      "iter=2,utc_time=17979051096.42,var=speed:1.5,var=course:110,modes=MODE@ACTIVE:SURVEYING");
  BOOST_TEST(s.iteration() == 2);
  BOOST_TEST(s.decision()[0].second == "1.5");
  BOOST_TEST(s.behaviors("active")[0].name == "waypt_survey");  // unchanged, kept
  BOOST_TEST(s.modes() == std::vector<std::string>{"MODE@ACTIVE:SURVEYING"});
  BOOST_TEST(domainText(s.field("ivpdomain")) == "[speed,0,4,41] [course,0,359,360]");
}

BOOST_AUTO_TEST_CASE(the_report_shows_the_helm_as_the_guides_listing) {
  HelmScope scope;  // paused by default
  scope.handleMail(stringMsg("IVPHELM_STATE", "DRIVE"), 0);
  scope.handleMail(stringMsg("IVPHELM_SUMMARY", kFirstSummary), 0);
  const std::string r = helmScopeReport(scope, frame());
  BOOST_TEST(contains(r, "(alpha)(PAUSED)===== uHelmScope Report ===== DRIVE (1)\n"), r);
  BOOST_TEST(contains(r, "  Helm Iteration: 1\n  IvP Functions:  1\n  Mode(s):\n"), r);
  BOOST_TEST(contains(r, "    SolveTime: 0.00 (max=0.00)\n    CreateTime: 0.00 (max=0.00)\n"), r);
  BOOST_TEST(contains(r, "    Halted: false (0 warnings)\n"), r);
  BOOST_TEST(contains(r,
                      "  Helm Decision: [speed,0,4,41] [course,0,359,360]\n    speed = 1.2\n"
                      "    course = 109\n"),
             r);
  BOOST_TEST(contains(r,
                      "  Behaviors Active: ----- (1)\n    waypt_survey [10.00] (pwt=100) (pcs=30) "
                      "(cpu=0) (upd=0/0)\n"),
             r);
  BOOST_TEST(contains(r, "  Behaviors Running: ----- (0)\n"), r);
  // Concise by default: the idle ones on one line.
  BOOST_TEST(
      contains(r, "  Behaviors Idle: ----- (2)\n    waypt_return [10.00], const_speed [10.00]\n"),
      r);
  BOOST_TEST(contains(r, "  Behaviors Completed: ----- (0)\n"), r);
  HelmScope one_per_line;
  one_per_line.handleMail(stringMsg("IVPHELM_SUMMARY", kFirstSummary), 0);
  one_per_line.onKey('b');
  BOOST_TEST(contains(helmScopeReport(one_per_line, frame()),
                      "    waypt_return [10.00] (upd=0/0)\n    const_speed [10.00] (upd=0/0)\n"));
}

BOOST_AUTO_TEST_CASE(the_moosdb_scope_lists_the_variables_with_their_sources) {
  HelmScope scope;
  scope.addScopeVars("DEPLOY, MISSION");
  scope.handleMail(stringMsg("IVPHELM_STATEVARS", "DEPLOY,RETURN"), 0);
  BOOST_TEST(scope.scopeVars() == std::vector<std::string>({"DEPLOY", "MISSION", "RETURN"}));
  BOOST_TEST((std::find(scope.subscriptions().begin(), scope.subscriptions().end(), "RETURN") !=
              scope.subscriptions().end()));
  scope.handleMail(stringMsg("DEPLOY", "true", 125.05, "pMarineViewer"), 100);
  std::string r = helmScopeReport(scope, frame());
  BOOST_TEST(contains(r, "# MOOSDB-SCOPE ----- (Hit '#' to en/disable)\n#\n# VarName"), r);
  BOOST_TEST(contains(r, "# DEPLOY   pMarineViewer  25.05  alpha   \"true\"\n"), r);
  BOOST_TEST(contains(r, "# MISSION  n/a            n/a    n/a\n"), r);
  scope.onKey('v');  // virgins off
  BOOST_TEST(!contains(helmScopeReport(scope, frame()), "# MISSION"));
  scope.onKey('t');  // truncation on
  BOOST_TEST(contains(helmScopeReport(scope, frame()), "pMari..iewer"));
  scope.onKey('#');
  BOOST_TEST(!contains(helmScopeReport(scope, frame()), "MOOSDB-SCOPE"));
}

BOOST_AUTO_TEST_CASE(the_behavior_posts_are_grouped_by_behavior) {
  HelmScope scope;
  scope.handleMail(stringMsg("WPT_INDEX", "0", 1, "pHelmIvP", "1:waypt_survey"), 0);
  scope.handleMail(
      stringMsg("BHV_STATUS", "name=waypt_return,partition=idle,state=idle,updates=n/a", 1,
                "pHelmIvP", "1:waypt_return"),
      0);
  scope.handleMail(stringMsg("WPT_STAT", "vname=alpha,behavior=waypt_survey,index=0,hits=0,dist=30",
                             84, "pHelmIvP", "84:waypt_survey"),
                   0);
  scope.handleMail(stringMsg("DESIRED_SPEED", "1.2", 84, "pHelmIvP", ""), 0);  // the helm's own
  const std::string r = helmScopeReport(scope, frame());
  BOOST_TEST(contains(r, "@ BEHAVIOR-POSTS TO MOOSDB ----- (Hit '@' to en/disable)\n@\n"), r);
  BOOST_TEST(contains(r, "@ BHV_STATUS  waypt_return  1     name=waypt_return,partition=idle"), r);
  BOOST_TEST(contains(r, "@ -----\n@ WPT_INDEX   waypt_survey  1     0\n"), r);
  BOOST_TEST(contains(r, "@ WPT_STAT    waypt_survey  84"), r);
  BOOST_TEST(!contains(r, "DESIRED_SPEED"));
  scope.onKey('t');
  BOOST_TEST(contains(helmScopeReport(scope, frame()), "name=waypt_return,p..te=idle,updates=n/a"));
  scope.onKey('@');
  BOOST_TEST(!contains(helmScopeReport(scope, frame()), "BEHAVIOR-POSTS"));
}

BOOST_AUTO_TEST_CASE(the_keys_change_the_refresh_and_content_modes) {
  HelmScope scope;
  BOOST_TEST((scope.refresh() == HelmScopeRefresh::Paused));
  BOOST_TEST(!scope.reportDue());  // paused: only a space asks for a report
  scope.onKey(' ');
  BOOST_TEST(scope.reportDue());
  scope.reportDrawn();
  BOOST_TEST(!scope.reportDue());
  scope.onKey('r');
  BOOST_TEST((scope.refresh() == HelmScopeRefresh::Streaming));
  scope.handleMail(stringMsg("IVPHELM_SUMMARY", kFirstSummary), 0);
  BOOST_TEST(scope.reportDue());  // streaming: each new summary
  scope.onKey('h');
  BOOST_TEST((scope.refresh() == HelmScopeRefresh::Paused));
  BOOST_TEST(contains(helmScopeReport(scope, frame()),
                      "Hit 'r' to resume outputs, or SPACEBAR for a single update"));
  scope.onKey('R');
  BOOST_TEST((scope.refresh() == HelmScopeRefresh::Unthrottled));
  BOOST_TEST(contains(helmScopeReport(scope, frame()), "(alpha)(STREAMING-FAST)"));
  BOOST_TEST(!scope.onKey('Q'));
}

BOOST_AUTO_TEST_CASE(the_warnings_life_events_and_modes_screens) {
  HelmScope scope;
  scope.handleMail(stringMsg("BHV_WARNING", "waypt_return: No waypts given", 108.9), 100);
  scope.handleMail(stringMsg("IVPHELM_LIFE_EVENT",
                             "iter=0,time=35.03, bname=waypt_survey, btype=BHV_Waypoint, "
                             "event=spawn, seed=helm_startup,iter=1"),
                   0);
  scope.handleMail(
      stringMsg("IVPHELM_MODESET", "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING"), 0);
  scope.handleMail(stringMsg("IVPHELM_SUMMARY", "iter=3,modes=MODE@ACTIVE:SURVEYING"), 0);
  scope.onKey('w');
  BOOST_TEST(contains(helmScopeReport(scope, frame()), "  [8.90] waypt_return: No waypts given\n"));
  scope.onKey('l');
  const std::string life = helmScopeReport(scope, frame());
  BOOST_TEST(contains(life, "35.03"), life);
  BOOST_TEST(contains(life, "waypt_survey"), life);
  BOOST_TEST(contains(life, "BHV_Waypoint"), life);
  scope.onKey('m');
  const std::string modes = helmScopeReport(scope, frame());
  BOOST_TEST(contains(modes, "  ACTIVE  <==\n    SURVEYING  <==\n    RETURNING\n  INACTIVE\n"),
             modes);
  scope.onKey('d');
  BOOST_TEST(contains(helmScopeReport(scope, frame()), "Mode(s): MODE@ACTIVE:SURVEYING"));
}

BOOST_AUTO_TEST_CASE(truncation_cuts_in_the_middle_or_at_the_end) {
  BOOST_TEST(truncateMiddle("pMarineViewer", 12) == "pMari..iewer");
  BOOST_TEST(truncateMiddle("short", 12) == "short");
  BOOST_TEST(truncateEnd("abcdefghij", 5) == "abcd+");
  BOOST_TEST(behaviorOfSourceAux("84:waypt_survey")->first == 84);
  BOOST_TEST(!behaviorOfSourceAux("HELM_VAR_INIT"));
  BOOST_TEST(!behaviorOfSourceAux("waypt:3"));
}
