#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "InProcessComms.h"
#include "PMissionEval.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("pmissioneval_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string block(const std::string& body) {
  return "TERM_REPORTING = false\nProcessConfig = pMissionEval\n{\n" + body + "}\n";
}

// Guide ch. 67.4.1: the Alpha mission's event flags checked in two aspects.
std::string alphaBlock(const std::string& report_file) {
  return block(
      "  lead_condition = CYCLE_FLAG = 1\n  pass_condition = WPT_FLAG = 5\n\n"
      "  lead_condition = ARRIVED = true\n  pass_condition = WPT_FLAG = 10\n"
      "  pass_condition = CYCLE_FLAG = 2\n\n"
      "  mission_form   = alpha_ufld\n  mission_mod    = mod1\n"
      "  report_file    = " +
      report_file +
      "\n  report_line_format = csp\n"
      "  report_column  = grade=$[GRADE]\n  report_column  = form=$[MISSION_FORM]\n"
      "  report_column  = mmod=$[MMOD]\n  report_column  = mhash_short=$[MHASH_SHORT]\n"
      "  report_column  = lshort_short=$[MHASH_LSHORT]\n"
      "  pass_flag = RESULT=success\n  fail_flag = RESULT=failed\n"
      "  result_flag = MISSION_EVALUATED = true\n  result_flag = DIST = $[ODOMETRY]\n");
}

void deliverLaps(InProcessComms& comms, int laps, double t0) {
  double t = t0;
  for (int lap = 1; lap <= laps; ++lap) {
    for (int w = 1; w <= 5; ++w) comms.Deliver("WPT_FLAG", (lap - 1) * 5.0 + w, "pHelmIvP", t += 1);
    comms.Deliver("CYCLE_FLAG", double(lap), "pHelmIvP", t);  // same helm iteration
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_event_flags_pass_and_write_the_report_line) {
  TempDir dir;
  const std::string results = dir.file("results.txt");
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(
      app.StartUp("pMissionEval", MissionFile::fromString(alphaBlock(results), "a.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  BOOST_TEST(app.sequence().aspects().size() == 2u);
  for (const char* var :
       {"CYCLE_FLAG", "WPT_FLAG", "ARRIVED", "ODOMETRY", "DB_UPTIME", "MISSION_HASH"})
    BOOST_TEST(comms.Subscriptions().has(var), var);
  comms.Connect();
  comms.Deliver("MISSION_HASH", "mhash=250117-1614B-MEEK-EROS,utc=1737148477.26", "pMissionHash",
                1);
  comms.Deliver("ODOMETRY", 1451.0, "uOdometry", 2);
  app.Step();
  BOOST_TEST(comms.PostedTo("MISSION_LCHECK_STAT").back().GetString() ==
             "unmet_lead_cond: [CYCLE_FLAG = 1]");
  deliverLaps(comms, 2, 10);
  app.Step();
  BOOST_TEST((app.grade() == MissionGrade::Pending));
  BOOST_TEST(app.sequence().currentIndex() == 1u);
  comms.Deliver("ARRIVED", "true", "pHelmIvP", 50);
  app.Step();
  BOOST_REQUIRE((app.grade() == MissionGrade::Pass));
  BOOST_TEST(comms.PostedTo("RESULT").back().GetString() == "success");
  BOOST_TEST(comms.PostedTo("MISSION_EVALUATED").back().GetString() == "true");
  BOOST_TEST(comms.PostedTo("MISSION_RESULT").back().GetString() == "pass");
  BOOST_TEST(comms.PostedTo("MISSION_LCHECK_STAT").back().GetString() == "pass");
  BOOST_REQUIRE(comms.PostedTo("DIST").size() == 1u);
  BOOST_TEST(comms.PostedTo("DIST")[0].GetDouble() == 1451.0);
  const std::string line =
      "grade=pass, form=alpha_ufld, mmod=mod1, mhash_short=MEEK-EROS, lshort_short=B-MEEK-EROS";
  BOOST_TEST(readFile(results) == line + "\n");
  BOOST_TEST(app.latestLine() == line);
  comms.Deliver("ARRIVED", "true", "pHelmIvP", 60);
  app.Step();
  BOOST_TEST(comms.PostedTo("MISSION_EVALUATED").size() == 1u);  // evaluated once
  BOOST_TEST(readFile(results) == line + "\n");

  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  const std::string text = cast->getFormattedString();
  for (const char* part : {"Overall State: pass", "logic_tests_stat: pass", "result flags: 2",
                           "MHASH_SHORT   MEEK-EROS", "Logic Sequence:", "report_col: mmod=$[MMOD]",
                           "latest_line: grade=pass", "Mail:ARRIVED"})
    BOOST_TEST(text.find(part) != std::string::npos, part << "\n" << text);
}

BOOST_AUTO_TEST_CASE(a_missed_count_fails_the_first_aspect) {
  TempDir dir;
  const std::string results = dir.file("results.txt");
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(
      app.StartUp("pMissionEval", MissionFile::fromString(alphaBlock(results), "a.moos"), comms));
  comms.Connect();
  comms.Deliver("WPT_FLAG", 4.0, "pHelmIvP", 5);
  comms.Deliver("CYCLE_FLAG", 1.0, "pHelmIvP", 6);
  comms.Deliver("WPT_FLAG", 5.0, "pHelmIvP", 7);  // too late for the first aspect
  app.Step();
  BOOST_REQUIRE((app.grade() == MissionGrade::Fail));
  BOOST_TEST(comms.PostedTo("RESULT").back().GetString() == "failed");
  BOOST_TEST(comms.PostedTo("MISSION_RESULT").back().GetString() == "fail");
  BOOST_TEST(comms.PostedTo("MISSION_LCHECK_STAT").back().GetString() ==
             "fail: aspect 0: unmet_pass_cond: [WPT_FLAG = 5]");
  // Macros without a value stay visible in the line rather than silently empty.
  BOOST_TEST(readFile(results) ==
             "grade=fail, form=alpha_ufld, mmod=mod1, mhash_short=$[MHASH_SHORT], "
             "lshort_short=$[MHASH_LSHORT]\n");
  BOOST_TEST(comms.PostedTo("DIST")[0].GetString() == "$[ODOMETRY]");
}

BOOST_AUTO_TEST_CASE(one_instant_is_graded_before_the_next_in_a_single_batch) {
  // Guide ch. 67.3.1 with a pass condition that only holds briefly: at a high time warp
  // both postings arrive in one batch, yet the grade is made at ARRIVED's instant.
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(app.StartUp("pMissionEval",
                            MissionFile::fromString(block("lead_condition = ARRIVED = true\n"
                                                          "pass_condition = ODOMETRY < 1500\n"
                                                          "pass_condition = FOUND_OBJECT = true\n"
                                                          "fail_condition = COLLISIONS > 0\n"),
                                                    "a.moos"),
                            comms));
  comms.Connect();
  comms.Deliver("FOUND_OBJECT", "true", "x", 1);
  comms.Deliver("COLLISIONS", 0.0, "x", 1);
  comms.Deliver("ODOMETRY", 1400.0, "x", 2);
  comms.Deliver("ARRIVED", "true", "x", 2);
  comms.Deliver("ODOMETRY", 1600.0, "x", 3);
  comms.Deliver("COLLISIONS", 1.0, "x", 3);
  app.Step();
  BOOST_TEST((app.grade() == MissionGrade::Pass));
  BOOST_TEST(comms.PostedTo("MISSION_EVALUATED").size() == 1u);
}

BOOST_AUTO_TEST_CASE(built_in_macros) {
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "pMissionEval",
      MissionFile::fromString(block("lead_condition = DONE = true\nmission_form = alpha\n"
                                    "result_flag = WALL = $[WALL_TIME]\n"
                                    "result_flag = STAMP = ${DATE} ${TIME}\n"),
                              "a.moos"),
      comms));
  comms.Connect();
  comms.Deliver("DB_UPTIME", 40.0, "MOOSDB_alpha", 1);
  comms.Deliver("MISSION_HASH", "mhash=250127-1826S-LUSH-ARMY,utc=1738020397.43", "p", 1);
  app.Step();
  BOOST_TEST(*app.macro("GRADE") == "pending");
  BOOST_TEST(*app.macro("MISSION_FORM") == "alpha");
  BOOST_TEST(*app.macro("MISSION_MOD") == "");
  BOOST_TEST(*app.macro("MHASH") == "mhash=250127-1826S-LUSH-ARMY,utc=1738020397.43");
  BOOST_TEST(*app.macro("MISSION_HASH") == *app.macro("MHASH"));
  BOOST_TEST(*app.macro("MHASH_UTC") == "1738020397.43");
  BOOST_TEST(*app.macro("MHASH_SHORT") == "LUSH-ARMY");
  BOOST_TEST(*app.macro("MHASH_LSHORT") == "S-LUSH-ARMY");
  BOOST_TEST(*app.macro("WALL_TIME") == "40.00");
  BOOST_TEST(std::regex_match(*app.macro("DATE"), std::regex(R"(\d{4}:\d{2}:\d{2})")));
  BOOST_TEST(std::regex_match(*app.macro("TIME"), std::regex(R"(\d{2}:\d{2}:\d{2})")));
  for (const char* two : {"MONTH", "DAY", "HOUR", "MIN", "SEC"})
    BOOST_TEST(app.macro(two)->size() == 2u, two);
  BOOST_TEST(app.macro("YEAR")->size() == 4u);
  BOOST_TEST(!app.macro("NEVER_POSTED"));
  BOOST_TEST(*app.macro("DB_UPTIME") == "40");
  comms.Deliver("DONE", "true", "x", 5);
  app.Step();
  BOOST_TEST(comms.PostedTo("WALL").back().GetDouble() == 40.0);
  BOOST_TEST(comms.PostedTo("STAMP").back().IsString());
}

BOOST_AUTO_TEST_CASE(guide_aliases_and_white_format) {
  TempDir dir;
  const std::string results = dir.file("r.log");
  PMissionEval app;
  InProcessComms comms("pMissionEval", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "pMissionEval",
      MissionFile::fromString(block("lead_condition = (OB_TOTAL_ENCOUNTERS > 25)\n"
                                    "pass_condition = OB_TOTAL_COLLISIONS = 0\n"
                                    "result_file = " +
                                    results +
                                    "\n"
                                    "result_col = min_sep=10\nreport_column = grade=$[GRADE]\n"
                                    "report_column = encounters=$[OB_TOTAL_ENCOUNTERS]\n"),
                              "o.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  comms.Connect();
  comms.Deliver("OB_TOTAL_COLLISIONS", 0.0, "u", 1);
  comms.Deliver("OB_TOTAL_ENCOUNTERS", 26.0, "u", 2);
  app.Step();
  BOOST_TEST(readFile(results) == "min_sep=10 grade=pass encounters=26\n");
}

BOOST_AUTO_TEST_CASE(bad_config_and_unwritable_report_are_warnings) {
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(
      app.StartUp("pMissionEval",
                  MissionFile::fromString(block("lead_condition = (A = 1\nlead_condition = B = 1\n"
                                                "pass_flag = NOEQUALS\nreport_line_format = tabs\n"
                                                "report_file = /no/such/dir/results.txt\n"
                                                "report_column = a=$[A]\n"),
                                          "b.moos"),
                  comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() >= 3u);
  comms.Connect();
  comms.Deliver("B", 1.0, "x", 1);
  app.Step();
  BOOST_TEST((app.grade() == MissionGrade::Pass));
  BOOST_TEST(app.GetAppCast().getRunWarningCount() >= 1u);  // could not write the report
}

BOOST_AUTO_TEST_CASE(no_conditions_is_warned_and_never_evaluated) {
  PMissionEval app;
  InProcessComms comms("pMissionEval", "alpha");
  BOOST_REQUIRE(app.StartUp("pMissionEval",
                            MissionFile::fromString(block("mission_form = x\n"), "n.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  comms.Connect();
  app.Step();
  app.Step();
  BOOST_TEST((app.grade() == MissionGrade::Pending));
  BOOST_TEST(comms.PostedTo("MISSION_EVALUATED").empty());
}
