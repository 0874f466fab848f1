#include <boost/test/unit_test.hpp>
#include <limits>
#include <random>

#include "AntlerConfig.h"

BOOST_AUTO_TEST_CASE(defaults) {
  MissionFile m =
      MissionFile::fromString("Processconfig = ANTLER\n{\n  Run = MOOSDB\n}\n", "a.moos");
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(m);
  BOOST_REQUIRE(c);
  BOOST_CHECK_EQUAL(c->ms_between_launches, 1000);
  BOOST_CHECK_EQUAL(c->executable_path, "");
  BOOST_CHECK(c->gentle_kill);
  BOOST_CHECK(!c->enable_distributed);
  BOOST_REQUIRE_EQUAL(c->launches.size(), 1u);
  BOOST_CHECK(c->problems.empty());
}

BOOST_AUTO_TEST_CASE(no_antler_block) {
  MissionFile m = MissionFile::fromString("ProcessConfig = pLogger\n{\n  a = 1\n}\n", "a.moos");
  BOOST_CHECK(!AntlerConfig::fromMission(m));
}

BOOST_AUTO_TEST_CASE(options_run_lines_and_helpers) {
  MissionFile m = MissionFile::fromString(
      R"(ServerPort = 9000
ProcessConfig = ANTLER
{
  MSBetweenLaunches = 200
  ExecutablePath = /opt/moos/bin
  GentleKill = false
  TermGracePeriod = 0.5

  Run = MOOSDB        @ NewConsole = false
  run = pHelmIvP      @ NewConsole = true, ExtraProcessParams=HParams
  HParams = --alias=pHelmIvP_Standby ,  --verbose
  Run = pShare        @ NewConsole = false ~ pShare_2
  Run = pMissing      @ ExtraProcessParams = NoSuch, XConfig = NoX
  Run =               @ NewConsole = false
  Run = pGui          @ NewConsole = true, XConfig = XGui
  XGui = -geometry 80x20+0+0, -T my title
}
)",
      "mission.moos");
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(m);
  BOOST_REQUIRE(c);
  BOOST_CHECK_EQUAL(c->ms_between_launches, 200);
  BOOST_CHECK_EQUAL(c->executable_path, "/opt/moos/bin/");
  BOOST_CHECK(!c->gentle_kill);
  BOOST_CHECK_EQUAL(c->term_grace_period, 0.5);
  BOOST_REQUIRE_EQUAL(c->launches.size(), 5u);
  BOOST_CHECK_EQUAL(c->launches[0].run.program, "MOOSDB");
  BOOST_CHECK_EQUAL(c->launches[0].run.line, 9);
  BOOST_CHECK_EQUAL(c->launches[1].run.program, "pHelmIvP");
  BOOST_REQUIRE_EQUAL(c->launches[1].extra_args.size(), 2u);
  BOOST_CHECK_EQUAL(c->launches[1].extra_args[0], "--alias=pHelmIvP_Standby");
  BOOST_CHECK_EQUAL(c->launches[1].extra_args[1], "--verbose");
  BOOST_CHECK_EQUAL(c->launches[2].run.moos_name, "pShare_2");
  BOOST_CHECK(c->launches[3].extra_args.empty());
  BOOST_REQUIRE_EQUAL(c->launches[4].xterm_args.size(), 2u);
  BOOST_CHECK_EQUAL(c->launches[4].xterm_args[1], "-T my title");
  BOOST_REQUIRE_EQUAL(c->problems.size(), 3u);
  BOOST_CHECK_EQUAL(c->problems[0],
                    "mission.moos:13: warning cannot find extra parameters named \"NoSuch\"");
  BOOST_CHECK_EQUAL(c->problems[1],
                    "mission.moos:13: warning: could not find resource string called \"NoX\"");
  BOOST_CHECK_EQUAL(c->problems[2], "mission.moos:14: no process specified - RUN=???");
}

BOOST_AUTO_TEST_CASE(systempath_and_bad_values) {
  MissionFile m = MissionFile::fromString(
      "ProcessConfig = ANTLER\n{\n  ExecutablePath = systemPath\n  MSBetweenLaunches = soon\n"
      "  GentleKill = perhaps\n  TermGracePeriod = -1\n  Run = A\n}\n",
      "b.moos");
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(m);
  BOOST_REQUIRE(c);
  BOOST_CHECK_EQUAL(c->executable_path, "");
  BOOST_CHECK_EQUAL(c->ms_between_launches, 0);  // atoi("soon"), as the original reads it
  BOOST_CHECK(c->gentle_kill);
  BOOST_CHECK_EQUAL(c->term_grace_period, 5.0);
  BOOST_REQUIRE_EQUAL(c->problems.size(), 3u);
  BOOST_CHECK_EQUAL(c->problems[0],
                    "b.moos:4: MSBetweenLaunches expects milliseconds, not \"soon\"");
  BOOST_CHECK_EQUAL(c->problems[1], "b.moos:5: GentleKill expects true or false, not \"perhaps\"");
  BOOST_CHECK_EQUAL(c->problems[2], "b.moos:6: TermGracePeriod expects seconds, not \"-1\"");
}

BOOST_AUTO_TEST_CASE(a_pause_beyond_an_int_is_the_longest_int) {
  MissionFile m = MissionFile::fromString(
      "ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 99999999999999999999\n  Run = A\n}\n",
      "c.moos");
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(m);
  BOOST_REQUIRE(c);
  BOOST_CHECK_EQUAL(c->ms_between_launches, std::numeric_limits<int>::max());
}

// ANTLER blocks assembled at random from Run-line fragments parse without crashing.
BOOST_AUTO_TEST_CASE(random_blocks_never_crash) {
  const std::vector<std::string> pieces = {"Run = ",      "pA",     "@",
                                           "~",           ",",      "=",
                                           "NewConsole=", "true",   "ExtraProcessParams=",
                                           "XConfig=",    "P",      "/",
                                           "PATH=",       "SYSTEM", "InhibitMOOSParams=",
                                           "x",           " ",      "\t"};
  std::mt19937 random(777);
  for (int round = 0; round < 500; ++round) {
    std::string block = "ProcessConfig = ANTLER\n{\n  P = a, b,,c\n";
    for (int line = 0; line < 5; ++line) {
      block += "  Run = ";
      for (int i = static_cast<int>(random() % 10); i > 0; --i)
        block += pieces[random() % pieces.size()];
      block += "\n";
    }
    block += "}\n";
    std::optional<AntlerConfig> c = AntlerConfig::fromMission(MissionFile::fromString(block));
    BOOST_REQUIRE(c);
    for (const AntlerLaunch& l : c->launches) {
      BOOST_CHECK(!l.run.program.empty());
      BOOST_CHECK(!l.run.moos_name.empty());
    }
  }
}
