// Distributed Antler's formats and choices (essentials.md §3.7).
#include <boost/test/unit_test.hpp>

#include "AntlerConfig.h"
#include "DistributedAntler.h"
#include "MissionFile.h"

namespace {

AntlerConfig configOf(const std::string& text) {
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(MissionFile::fromString(text));
  BOOST_REQUIRE(c);
  return *c;
}

const char* kMission = R"(ServerPort = 9000
// a comment line

   define: VEH = abe
ProcessConfig = ANTLER
{
  EnableDistributed = true
  KillOnDBDisconnect = false
  Run = MOOSDB @ NewConsole = false     // the primary's
  Run = pFakeA @ NewConsole = false, AntlerID = drone1
  Run = pFakeB @ NewConsole = false, AntlerID = DRONE1 ~ pFakeB_2
  Run = pShare @ AntlerID = drone2
}
ProcessConfig = ${VEH}
{
  event = var=X, val="99 // not a comment", time=1   // a comment
}
)";

}  // namespace

BOOST_AUTO_TEST_CASE(client_names) {
  BOOST_TEST(antlerClientName("") == "Antler{}");
  BOOST_TEST(antlerClientName("drone1") == "Antler{drone1}");
}

BOOST_AUTO_TEST_CASE(the_thinned_mission_has_the_filter_line_and_only_valid_lines) {
  MissionFile mission = MissionFile::fromString(kMission);
  std::string value = thinnedMissionFile({"MOOSDB", "pFakeA"}, mission.validLines());
  BOOST_TEST(value ==
             "ANTLERFILTER:MOOSDB pFakeA \n"
             "ServerPort = 9000\n"
             "define: VEH = abe\n"
             "ProcessConfig = ANTLER\n"
             "{\n"
             "EnableDistributed = true\n"
             "KillOnDBDisconnect = false\n"
             "Run = MOOSDB @ NewConsole = false\n"
             "Run = pFakeA @ NewConsole = false, AntlerID = drone1\n"
             "Run = pFakeB @ NewConsole = false, AntlerID = DRONE1 ~ pFakeB_2\n"
             "Run = pShare @ AntlerID = drone2\n"
             "}\n"
             "ProcessConfig = abe\n"
             "{\n"
             "event = var=X, val=\"99 // not a comment\", time=1\n"
             "}\n");
  BOOST_TEST(thinnedMissionFile({}, {"A = 1"}) == "ANTLERFILTER:\nA = 1\n");
}

BOOST_AUTO_TEST_CASE(a_received_mission_splits_into_filter_and_text) {
  ReceivedMission m = parseMissionFile("antlerfilter: pA  pB\tpC \nA = 1\nB = 2\n");
  BOOST_TEST(m.filter == (std::vector<std::string>{"pA", "pB", "pC"}));
  BOOST_TEST(m.text == "A = 1\nB = 2\n");

  ReceivedMission empty = parseMissionFile("ANTLERFILTER:\nA = 1\n");
  BOOST_TEST(empty.filter.empty());
  BOOST_TEST(empty.text == "A = 1\n");

  ReceivedMission none = parseMissionFile("A = 1\nB = 2\n");
  BOOST_TEST(none.filter.empty());
  BOOST_TEST(none.text == "A = 1\nB = 2\n");
}

BOOST_AUTO_TEST_CASE(the_round_trip_reads_back_as_the_same_antler_block) {
  MissionFile mission = MissionFile::fromString(kMission);
  ReceivedMission m = parseMissionFile(thinnedMissionFile({}, mission.validLines()));
  AntlerConfig c = configOf(m.text);
  BOOST_TEST(c.enable_distributed);
  BOOST_TEST(!c.kill_on_db_disconnect);
  BOOST_REQUIRE(c.launches.size() == 4u);
  BOOST_TEST(c.launches[2].run.moos_name == "pFakeB_2");
  BOOST_TEST(c.launches[2].run.antler_id == "DRONE1");
  // A drone's app reads its quoted values as the primary's would.
  std::vector<ConfigParam> abe = MissionFile::fromString(m.text).block("abe");
  BOOST_REQUIRE(abe.size() == 1u);
  BOOST_TEST(abe[0].quoted_value == mission.block("abe")[0].quoted_value);
  BOOST_TEST(abe[0].value == mission.block("abe")[0].value);
}

BOOST_AUTO_TEST_CASE(the_filter_only_grows) {
  std::vector<std::string> filter;
  growFilter(filter, {"pA", "pB"});
  growFilter(filter, {"pB", "pC"});
  growFilter(filter, {});
  BOOST_TEST(filter == (std::vector<std::string>{"pA", "pB", "pC"}));
}

BOOST_AUTO_TEST_CASE(the_primary_keeps_the_lines_without_antler_id) {
  AntlerConfig c = configOf(kMission);
  std::vector<std::string> launched;
  for (const AntlerLaunch& l : c.launches)
    if (primaryLaunches(l, c.enable_distributed, {})) launched.push_back(l.run.moos_name);
  BOOST_TEST(launched == (std::vector<std::string>{"MOOSDB"}));
  // Without EnableDistributed an AntlerID means nothing; the filter still applies.
  BOOST_TEST(primaryLaunches(c.launches[1], false, {}));
  BOOST_TEST(!primaryLaunches(c.launches[1], false, {"MOOSDB"}));
  BOOST_TEST(!primaryLaunches(c.launches[0], true, {"pFakeA"}));
}

BOOST_AUTO_TEST_CASE(a_drone_takes_its_own_lines_any_case) {
  AntlerConfig c = configOf(kMission);
  auto names = [&](const std::string& drone, const std::vector<std::string>& filter,
                   bool distributed) {
    std::vector<std::string> out;
    for (const AntlerLaunch& l : c.launches)
      if (droneLaunches(l, distributed, drone, filter)) out.push_back(l.run.moos_name);
    return out;
  };
  BOOST_TEST(names("drone1", {}, true) == (std::vector<std::string>{"pFakeA", "pFakeB_2"}));
  BOOST_TEST(names("Drone2", {}, true) == (std::vector<std::string>{"pShare"}));
  BOOST_TEST(names("drone3", {}, true).empty());
  // The filter is exact, like the primary's.
  BOOST_TEST(names("drone1", {"pFakeB_2"}, true) == (std::vector<std::string>{"pFakeB_2"}));
  BOOST_TEST(names("drone1", {"pfakeb_2"}, true).empty());
  // A mission that does not enable distribution runs entirely on the drone.
  BOOST_TEST(names("drone3", {}, false).size() == 4u);
}

BOOST_AUTO_TEST_CASE(runtime_file_name) {
  std::tm t{};
  t.tm_mday = 5;
  t.tm_mon = 7;  // August
  t.tm_year = 2026 - 1900;
  t.tm_hour = 18;
  t.tm_min = 22;
  BOOST_TEST(runtimeMissionName(t) == "runtime__5_8_2026_____18_22.moos");
  t.tm_mday = 31;
  t.tm_mon = 11;
  t.tm_hour = 7;
  t.tm_min = 3;
  BOOST_TEST(runtimeMissionName(t) == "runtime__31_12_2026_____07_03.moos");
}

BOOST_AUTO_TEST_CASE(status_messages) {
  std::string s = antlerStatus("Launched", "pFakeA", "drone1");
  BOOST_TEST(s == "Action=Launched,Process=pFakeA,AntlerID=drone1");
  BOOST_TEST(*remoteStatusLine(s) == "   [rmt] Process pFakeA has Launched (by drone1)");
  BOOST_TEST(*remoteStatusLine(antlerStatus("Quit", "pFakeA", "drone1")) ==
             "   [rmt] Process pFakeA has Quit (by drone1)");
  BOOST_TEST(!remoteStatusLine("hello"));
}
