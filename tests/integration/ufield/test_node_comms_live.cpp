// uFldNodeComms with a real MOOSDB (users guide ch. 95): node reports in, and node reports
// and node messages out to the vehicles in range only.
#include <boost/test/unit_test.hpp>
#include <cstdio>

#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {
struct TempFile {
  std::string path;
  ~TempFile() { std::remove(path.c_str()); }
};

size_t countKey(const std::vector<CMOOSMsg>& mail, const std::string& key) {
  size_t n = 0;
  for (const CMOOSMsg& m : mail) n += (m.GetKey() == key);
  return n;
}
}  // namespace

BOOST_AUTO_TEST_CASE(reports_and_messages_reach_only_the_vehicles_in_range) {
  MOOSDBProcess db({}, "Community = shoreside\n");
  TempFile mission{moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nCommunity = shoreside\nTERM_REPORTING = false\n\n"
          "ProcessConfig = uFldNodeComms\n{\n  AppTick = 10\n  CommsTick = 10\n"
          "  comms_range = 100\n  critical_range = 10\n  stale_time = 60\n"
          "  min_msg_interval = 0\n  view_node_rpt_pulses = true\n}\n",
      ".moos")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  for (const char* v : {"NODE_REPORT_BRAVO", "NODE_REPORT_CHARLIE", "NODE_MESSAGE_BRAVO",
                        "NODE_MESSAGE_CHARLIE", "VIEW_COMMS_PULSE", "APPCAST"})
    watch.registerVar(v);
  TestProcess comms("uFldNodeComms", {mission.path});
  // Its first appcast comes after it subscribed: reports posted from then on reach it.
  const auto started = watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "APPCAST"; }, 10);
  BOOST_REQUIRE_MESSAGE(countKey(started, "APPCAST") == 1u, comms.errorOutput());

  WireTestClient shore_pshare(db.port());
  shore_pshare.handshake("pShare");
  // bravo 50 m from alpha, charlie 300 m away.
  shore_pshare.notify("NODE_REPORT", std::string("NAME=bravo,X=50,Y=0,SPD=0,HDG=0,TYPE=kayak"));
  shore_pshare.notify("NODE_REPORT", std::string("NAME=charlie,X=300,Y=0,SPD=0,HDG=0,TYPE=kayak"));
  shore_pshare.notify("NODE_REPORT", std::string("NAME=alpha,X=0,Y=0,SPD=1,HDG=90,TYPE=kayak"));
  const auto reports = watch.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "NODE_REPORT_BRAVO" && m.GetString().find("NAME=alpha") == 0;
      },
      15);
  BOOST_REQUIRE_MESSAGE(countKey(reports, "NODE_REPORT_BRAVO") >= 1u, comms.output());

  // charlie's message goes first: once bravo's (and its pulse, posted after it) arrives,
  // charlie's was decided.
  shore_pshare.notify("NODE_MESSAGE",
                      std::string("src_node=alpha,dest_node=charlie,var_name=X,string_val=far"));
  shore_pshare.notify("NODE_MESSAGE",
                      std::string("src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5"));
  const auto msgs = watch.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "VIEW_COMMS_PULSE" &&
               m.GetString().find("label=ALPHA2BRAVO_MSG") != std::string::npos;
      },
      15);
  BOOST_REQUIRE_EQUAL(countKey(msgs, "NODE_MESSAGE_BRAVO"), 1u);
  for (const CMOOSMsg& m : msgs)
    if (m.GetKey() == "NODE_MESSAGE_BRAVO")
      BOOST_TEST(m.GetString() == "src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5");
  BOOST_TEST(countKey(reports, "NODE_REPORT_CHARLIE") + countKey(msgs, "NODE_REPORT_CHARLIE") ==
             0u);
  BOOST_TEST(countKey(msgs, "NODE_MESSAGE_CHARLIE") == 0u);
  bool white_pulse = false;
  for (const CMOOSMsg& m : msgs)
    if (m.GetKey() == "VIEW_COMMS_PULSE" &&
        m.GetString().find("label=ALPHA2BRAVO_MSG") != std::string::npos)
      white_pulse = m.GetString().find("fill_color=white") != std::string::npos;
  BOOST_TEST(white_pulse);
}
