// The five uField apps through InProcessComms: configuration blocks as real missions write
// them (m2_berta), and what the apps then post, against the original's m2_berta logs.
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "InProcessComms.h"
#include "MissionFile.h"
#include "PHostInfo.h"
#include "UFldMessageHandler.h"
#include "UFldNodeBroker.h"
#include "UFldNodeComms.h"
#include "UFldShoreBroker.h"

namespace {
MissionFile mission(const std::string& community, const std::string& app,
                    const std::string& block) {
  return MissionFile::fromString(
      "ServerHost = localhost\nServerPort = 9470\nCommunity = " + community +
          "\nTERM_REPORTING = false\n"
          "LatOrigin = 43.8253\nLongOrigin = -70.3304\n"
          "ProcessConfig = " +
          app + "\n{\n" + block + "}\n",
      "t.moos");
}

std::vector<std::string> strings(const std::vector<CMOOSMsg>& msgs) {
  std::vector<std::string> v;
  for (const CMOOSMsg& m : msgs) v.push_back(m.GetString());
  return v;
}

std::string configWarnings(const AppCastingMOOSApp& app) {
  std::string text;
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
  return text;
}

// meta_shoreside.moos of m2_berta.
const char* const kShoreBlock =
    "  AppTick = 1\n  CommsTick = 1\n"
    "  auto_bridge_appcast = true\n"
    "  qbridge  = DEPLOY, RETURN, STATION_KEEP, NODE_REPORT, NODE_MESSAGE\n"
    "  qbridge  = MOOS_MANUAL_OVERRIDE, AVOID, UP_LOITER\n"
    "  qbridge  = RETURN_UPDATES, BCM_DISPLAY_RADII\n"
    "  qbridge  = CONTACT_INFO, NODE_GROUP_UPDATE\n"
    "  qbridge  = BHV_ABLE_FILTER\n"
    "  bridge   = src=UP_LOITER_$N, alias=UP_LOITER\n"
    "  bridge   = src=DRIFT_VECTOR_ADD, alias=DRIFT_VECTOR_ADD\n"
    "  bridge   = src=HELM_MAP_CLEAR, alias=HELM_MAP_CLEAR\n"
    "  bridge   = src=MISSION_HASH, alias=MISSION_HASH\n";

// meta_vehicle.moos of m2_berta.
const char* const kNodeBlock =
    "  AppTick = 1\n  CommsTick = 1\n"
    "  try_shore_host = pshare_route=localhost:9480\n"
    "  bridge = src=VIEW_POLYGON\n  bridge = src=VIEW_CIRCLE\n  bridge = src=VIEW_POINT\n"
    "  bridge = src=VIEW_SEGLIST\n"
    "  bridge = src=NODE_REPORT_LOCAL,  alias=NODE_REPORT\n"
    "  bridge = src=NODE_MESSAGE_LOCAL, alias=NODE_MESSAGE\n";
}  // namespace

// The 35 shares the original's shoreside asked for when abe connected, in its order.
BOOST_AUTO_TEST_CASE(shore_broker_requests_the_m2_berta_shares_in_the_originals_order) {
  UFldShoreBroker app;
  InProcessComms comms("uFldShoreBroker", "shoreside");
  BOOST_REQUIRE(
      app.StartUp("uFldShoreBroker", mission("shoreside", "uFldShoreBroker", kShoreBlock), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, configWarnings(app));
  comms.Connect();
  comms.Deliver("PHI_HOST_INFO",
                "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
                "pshare_iroutes=localhost:9480,hostip_alts=,timewarp=1",
                "pHostInfo");
  app.Step();
  BOOST_TEST(strings(comms.PostedTo("UFSB_QBRIDGE_VARS")) ==
             std::vector<std::string>{"APPCAST_REQ,AVOID,BCM_DISPLAY_RADII,BHV_ABLE_FILTER,"
                                      "CONTACT_INFO,DEPLOY,MOOS_MANUAL_OVERRIDE,"
                                      "NODE_GROUP_UPDATE,NODE_MESSAGE,NODE_REPORT,REALMCAST_REQ,"
                                      "RETURN,RETURN_UPDATES,STATION_KEEP,UP_LOITER"});
  comms.Deliver("NODE_BROKER_PING",
                "community=abe,hostip=localhost,port_db=9471,port_udp=9481,"
                "pshare_iroutes=localhost:9481,timewarp=1,time=1.0,key=0",
                "uFldNodeBroker");
  app.Step();
  const char* const expected[] = {"MISSION_HASH MISSION_HASH",
                                  "HELM_MAP_CLEAR HELM_MAP_CLEAR",
                                  "DRIFT_VECTOR_ADD DRIFT_VECTOR_ADD",
                                  "UP_LOITER_1 UP_LOITER",
                                  "BHV_ABLE_FILTER_ALL BHV_ABLE_FILTER",
                                  "BHV_ABLE_FILTER_ABE BHV_ABLE_FILTER",
                                  "CONTACT_INFO_ALL CONTACT_INFO",
                                  "CONTACT_INFO_ABE CONTACT_INFO",
                                  "NODE_GROUP_UPDATE_ALL NODE_GROUP_UPDATE",
                                  "NODE_GROUP_UPDATE_ABE NODE_GROUP_UPDATE",
                                  "RETURN_UPDATES_ALL RETURN_UPDATES",
                                  "RETURN_UPDATES_ABE RETURN_UPDATES",
                                  "BCM_DISPLAY_RADII_ALL BCM_DISPLAY_RADII",
                                  "BCM_DISPLAY_RADII_ABE BCM_DISPLAY_RADII",
                                  "MOOS_MANUAL_OVERRIDE_ALL MOOS_MANUAL_OVERRIDE",
                                  "MOOS_MANUAL_OVERRIDE_ABE MOOS_MANUAL_OVERRIDE",
                                  "AVOID_ALL AVOID",
                                  "AVOID_ABE AVOID",
                                  "UP_LOITER_ALL UP_LOITER",
                                  "UP_LOITER_ABE UP_LOITER",
                                  "DEPLOY_ALL DEPLOY",
                                  "DEPLOY_ABE DEPLOY",
                                  "RETURN_ALL RETURN",
                                  "RETURN_ABE RETURN",
                                  "STATION_KEEP_ALL STATION_KEEP",
                                  "STATION_KEEP_ABE STATION_KEEP",
                                  "NODE_REPORT_ALL NODE_REPORT",
                                  "NODE_REPORT_ABE NODE_REPORT",
                                  "NODE_MESSAGE_ALL NODE_MESSAGE",
                                  "NODE_MESSAGE_ABE NODE_MESSAGE",
                                  "REALMCAST_REQ_ALL REALMCAST_REQ",
                                  "REALMCAST_REQ_ABE REALMCAST_REQ",
                                  "APPCAST_REQ_ALL APPCAST_REQ",
                                  "APPCAST_REQ_ABE APPCAST_REQ",
                                  "NODE_BROKER_ACK_ABE NODE_BROKER_ACK"};
  const std::vector<std::string> cmds = strings(comms.PostedTo("PSHARE_CMD"));
  BOOST_REQUIRE_EQUAL(cmds.size(), std::size(expected));
  for (size_t i = 0; i < cmds.size(); ++i) {
    std::istringstream pair(expected[i]);
    std::string src, dest;
    pair >> src >> dest;
    BOOST_TEST(cmds[i] ==
               "cmd=output,src_name=" + src + ",dest_name=" + dest + ",route=localhost:9481");
  }
  const auto acks = comms.PostedTo("NODE_BROKER_ACK_ABE");
  BOOST_REQUIRE_EQUAL(acks.size(), 1u);
  BOOST_TEST(acks[0].GetString().find("community=shoreside,hostip=localhost,port_db=9470,") == 0u);
  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->getFormattedString().find("New node discovered: abe") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(node_broker_bridges_the_m2_berta_variables_after_the_ack) {
  UFldNodeBroker app;
  InProcessComms comms("uFldNodeBroker", "abe");
  BOOST_REQUIRE(app.StartUp("uFldNodeBroker", mission("abe", "uFldNodeBroker", kNodeBlock), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, configWarnings(app));
  comms.Connect();
  comms.Deliver("PHI_HOST_INFO",
                "community=abe,hostip=localhost,port_db=9471,port_udp=9481,"
                "pshare_iroutes=localhost:9481,hostip_alts=,timewarp=1",
                "pHostInfo");
  app.Step();
  app.Step();
  BOOST_TEST(comms.PostedTo("NODE_BROKER_PING_0").size() == 1u);
  comms.ClearPosted();
  comms.Deliver("NODE_BROKER_ACK",
                "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
                "pshare_iroutes=localhost:9480,timewarp=1,status=ok,key=0,id=5",
                "uFldShoreBroker");
  app.Step();
  BOOST_TEST(strings(comms.PostedTo("NODE_PSHARE_VARS")) ==
             std::vector<std::string>{"NODE_MESSAGE,NODE_REPORT,VIEW_SEGLIST,VIEW_POINT,"
                                      "VIEW_CIRCLE,VIEW_POLYGON,REALMCAST,WATCHCAST,"
                                      "REALMCAST_CHANNELS,APPCAST,NODE_PSHARE_VARS"});
  const std::vector<std::string> cmds = strings(comms.PostedTo("PSHARE_CMD"));
  BOOST_REQUIRE_EQUAL(cmds.size(), 11u);
  BOOST_TEST(cmds[0] ==
             "cmd=output,src_name=NODE_MESSAGE_LOCAL,dest_name=NODE_MESSAGE,route=localhost:9480");
  BOOST_TEST(cmds[10] ==
             "cmd=output,src_name=NODE_PSHARE_VARS,dest_name=NODE_PSHARE_VARS,"
             "route=localhost:9480");
  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->getFormattedString().find("All Phases complete") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(node_broker_without_auto_bridges_and_with_a_bad_bridge_line) {
  UFldNodeBroker app;
  InProcessComms comms("uFldNodeBroker", "abe");
  BOOST_REQUIRE(app.StartUp("uFldNodeBroker",
                            mission("abe", "uFldNodeBroker",
                                    "  try_shore_host = pshare_route=localhost:9480\n"
                                    "  auto_bridge_appcast = false\n"
                                    "  auto_bridge_realmcast = false\n"
                                    "  bridge = alias=X\n  bridge = src=NODE_REPORT_LOCAL, "
                                    "alias=NODE_REPORT\n"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  BOOST_TEST(app.broker().pshareVars() == "NODE_REPORT,NODE_PSHARE_VARS");
}

BOOST_AUTO_TEST_CASE(phostinfo_posts_the_mission_port_and_forced_address) {
  PHostInfo app;
  InProcessComms comms("pHostInfo", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "pHostInfo", mission("shoreside", "pHostInfo", "  default_hostip_force = localhost\n"),
      comms));
  comms.Connect();
  comms.Deliver("PSHARE_INPUT_SUMMARY", "localhost:9480", "pShare");
  app.Step();
  BOOST_TEST(strings(comms.PostedTo("PHI_HOST_PORT_DB")) == std::vector<std::string>{"9470"});
  BOOST_TEST(strings(comms.PostedTo("PHI_HOST_INFO")) ==
             std::vector<std::string>{"community=shoreside,hostip=localhost,port_db=9470,"
                                      "port_udp=9480,pshare_iroutes=localhost:9480,hostip_alts=,"
                                      "timewarp=1"});
  std::ostringstream example;
  app.PrintExample(example);
  BOOST_TEST(example.str().find("default_hostip_force") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(node_comms_app_forwards_reports_within_its_configured_range) {
  UFldNodeComms app;
  InProcessComms comms("uFldNodeComms", "shoreside");
  BOOST_REQUIRE(app.StartUp("uFldNodeComms",
                            mission("shoreside", "uFldNodeComms",
                                    "  comms_range = 500\n  critical_range = 25\n"
                                    "  min_msg_interval = 15\n  max_msg_length = 1000\n"
                                    "  groups = true\n  app_logging = true\n"
                                    "  view_node_rpt_pulses = false\n"
                                    "  stealth = vname=abe, stealth=0.8\n"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, configWarnings(app));
  comms.Connect();
  comms.Deliver("NODE_REPORT", "NAME=abe,X=0,Y=0,SPD=0,HDG=0,TYPE=kayak", "pNodeReporter");
  comms.Deliver("NODE_REPORT", "NAME=ben,LAT=43.8253,LON=-70.328,TYPE=kayak", "pNodeReporter");
  comms.Deliver("NODE_REPORT", "NAME=cal,X=900,Y=0,TYPE=kayak", "pNodeReporter");
  app.Step();
  BOOST_TEST(comms.PostedTo("NODE_REPORT_ABE").size() == 1u);
  BOOST_TEST(comms.PostedTo("NODE_REPORT_BEN").size() == 1u);
  BOOST_TEST(comms.PostedTo("NODE_REPORT_CAL").empty());
  BOOST_TEST(comms.PostedTo("VIEW_COMMS_PULSE").empty());
  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->getFormattedString().find("Comms Range: 500") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(message_handler_app_posts_with_the_sender_as_aux_source) {
  UFldMessageHandler app;
  InProcessComms comms("uFldMessageHandler", "bravo");
  BOOST_REQUIRE(app.StartUp("uFldMessageHandler",
                            mission("bravo", "uFldMessageHandler",
                                    "  msg_flag = RETURN=true\n"
                                    "  bad_msg_flag = TOTAL_BAD=$[BAD_CTR]\n"
                                    "  aux_info = node+app\n  app_logging = true\n"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, configWarnings(app));
  comms.Connect();
  comms.Deliver("NODE_MESSAGE", "src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5",
                "uFldNodeComms");
  app.Step();
  const auto speed = comms.PostedTo("SPEED");
  BOOST_REQUIRE_EQUAL(speed.size(), 1u);
  BOOST_TEST(speed[0].GetDouble() == 2.5);
  BOOST_TEST(speed[0].GetSource() == "uFldMessageHandler");
  BOOST_TEST(speed[0].GetSourceAux() == "alpha");
  BOOST_TEST(strings(comms.PostedTo("RETURN")) == std::vector<std::string>{"true"});
  BOOST_TEST(strings(comms.PostedTo("UMH_SUMMARY_MSGS")).back() == "total=1,valid=1,rejected=0");
}

BOOST_AUTO_TEST_CASE(phostinfo_hostip_switch_forces_the_address) {
  PHostInfo app;
  app.SetCommandLine(
      AppCommandLine::parse(std::vector<std::string>{"pHostInfo", "t.moos", "--HOSTIP=10.1.2.3"}));
  InProcessComms comms("pHostInfo", "abe");
  BOOST_REQUIRE(app.StartUp("pHostInfo", mission("abe", "pHostInfo", ""), comms));
  comms.Connect();
  app.Step();
  BOOST_TEST(strings(comms.PostedTo("PHI_HOST_IP")) == std::vector<std::string>{"10.1.2.3"});
  BOOST_TEST(strings(comms.PostedTo("PHI_HOST_IP_VERBOSE")) ==
             std::vector<std::string>{"USER_HARD_CONFIGURED=10.1.2.3"});
}
