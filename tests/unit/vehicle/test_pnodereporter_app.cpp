#include <boost/test/unit_test.hpp>

#include "InProcessComms.h"
#include "NodeRecord.h"
#include "PNodeReporter.h"

namespace {
const char* kMission = R"(Community = alpha
LatOrigin  = 43.825300
LongOrigin = -70.330400
TERM_REPORTING = false
ProcessConfig = pNodeReporter
{
  AppTick    = 2
  CommsTick	 = 2
  platform_type   = kayak
  platform_color  = yellow
  platform_length = 4
  platform_aspect = ID=439
  rider = var=ENGINE_TEMP, rfid=ETMP, policy=always, prec=2
  json_report = NODE_REPORT_JSON
  plat_report_input = PAYLOAD_BREACH
}
)";

std::optional<NodeRecord> lastReport(const InProcessComms& c) {
  auto m = c.PostedTo("NODE_REPORT_LOCAL");
  if (m.empty()) return std::nullopt;
  return stringToNodeRecord(m.back().GetString());
}
}  // namespace

BOOST_AUTO_TEST_CASE(alpha_node_reports) {
  PNodeReporter app;
  InProcessComms comms("pNodeReporter", "alpha");
  BOOST_REQUIRE(app.StartUp("pNodeReporter", MissionFile::fromString(kMission, "a.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.PostedTo("NODE_REPORT_LOCAL").empty());  // no navigation yet
  BOOST_TEST(comms.Subscriptions().has("ENGINE_TEMP"));

  comms.Deliver("NAV_X", 51.71);
  comms.Deliver("NAV_Y", -35.5);
  comms.Deliver("NAV_SPEED", 2.0);
  comms.Deliver("NAV_HEADING", 118.85);
  comms.Deliver("NAV_DEPTH", 0.0);
  comms.Deliver("IVPHELM_STATE", "DRIVE");
  comms.Deliver("IVPHELM_SUMMARY", "iter=72,modes=MODE@ACTIVE:LOITERING,halted=false");
  comms.Deliver("IVPHELM_ALLSTOP", "clear");
  comms.Deliver("ENGINE_TEMP", 145.3217);
  comms.Deliver("PAYLOAD_BREACH", "false");
  app.Step();
  auto rec = lastReport(comms);
  BOOST_REQUIRE(rec);
  BOOST_TEST(rec->name == "alpha");
  BOOST_TEST(*rec->x == 51.71);
  BOOST_TEST(rec->type == "kayak");
  BOOST_TEST(rec->color == "yellow");
  BOOST_TEST(*rec->length == 4.0);
  BOOST_TEST(rec->mode == "MODE@ACTIVE:LOITERING");
  BOOST_TEST(rec->allstop == "clear");
  BOOST_TEST(!rec->lat);  // literal crossfill: no NAV_LAT, no LAT
  const std::string spec = comms.PostedTo("NODE_REPORT_LOCAL").back().GetString();
  BOOST_TEST(spec.find("ID=439,ETMP=145.32") != std::string::npos);
  BOOST_TEST(comms.PostedTo("NODE_REPORT_JSON").back().GetString().front() == '{');
  BOOST_TEST(
      comms.PostedTo("PLATFORM_REPORT_LOCAL").back().GetString().find("platform=alpha,utc_time=") ==
      0u);

  comms.Deliver("IVPHELM_STATE", "PARK");
  app.Step();
  BOOST_TEST(lastReport(comms)->mode == "DISENGAGED");

  const size_t before = comms.PostedTo("NODE_REPORT_LOCAL").size();
  comms.Deliver("PNR_PAUSE", "toggle");
  app.Step();
  BOOST_TEST(comms.PostedTo("NODE_REPORT_LOCAL").size() == before);
  comms.Deliver("PNR_PAUSE", "false");
  app.Step();
  BOOST_TEST(comms.PostedTo("NODE_REPORT_LOCAL").size() == before + 1);
}

BOOST_AUTO_TEST_CASE(json_only_and_mission_hash) {
  const char* m = R"(Community = bravo
TERM_REPORTING = false
ProcessConfig = pNodeReporter
{
  json_report = true
  crossfill_policy = sideways
}
)";
  PNodeReporter app;
  InProcessComms comms("pNodeReporter", "bravo");
  BOOST_REQUIRE(app.StartUp("pNodeReporter", MissionFile::fromString(m, "b.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  comms.Connect();
  comms.Deliver("MISSION_HASH", "mhash=221119-1255K-NEAR-MILK,utc=1668880538.69");
  comms.Deliver("NAV_X", 0.0);
  comms.Deliver("NAV_Y", 0.0);
  app.Step();
  comms.Deliver("NAV_X", 3.0);
  comms.Deliver("NAV_Y", 4.0);
  app.Step();
  const std::string json = comms.PostedTo("NODE_REPORT_LOCAL").back().GetString();
  BOOST_TEST(json.find("{\"NAME\": \"bravo\", \"X\": 3, \"Y\": 4") == 0u);
  BOOST_TEST(lastReport(comms)->mode == "NOHELM-EVER");
  BOOST_TEST(comms.PostedTo("PNR_MHASH").back().GetString() ==
             "mhash=221119-1255K-NEAR-MILK,ext=5.0");
}
