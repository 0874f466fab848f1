// Two pShare cores on an in-process bus (no sockets): what one shares arrives at the other
// with its type, source, aux source, community and time; white lists, echo suppression,
// duplicate frames, other hosts' frames and the 48 kB limit.
#include <boost/test/unit_test.hpp>
#include <mutex>

#include "InProcessTransport.h"
#include "ShareCore.h"
#include "ShareFrame.h"
#include "ShareTestResolver.h"

namespace {

struct Community {
  explicit Community(InProcessBus& bus, uint64_t id, std::string my_ip = "10.0.0.2")
      : transport(bus), core(transport, options(std::move(my_ip)), id, [this](CMOOSMsg& m) {
          std::lock_guard<std::mutex> lock(mutex);
          imported.push_back(m);
        }) {}

  static ShareCoreOptions options(std::string my_ip) {
    ShareCoreOptions o;
    o.is_local = [my_ip](const std::string& ip) { return ip == my_ip || ip.rfind("127.", 0) == 0; };
    return o;
  }
  void output(const std::string& line, double now = 0) {
    ShareRequest r = ShareRequestParser({}, testResolver()).output(line);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.error);
    for (const ShareSpec& s : r.outputs) core.addOutput(s, now);
  }
  void input(const std::string& line) {
    ShareRequest r = ShareRequestParser({}, testResolver()).input(line);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.error);
    for (const InputSpec& s : r.inputs) BOOST_REQUIRE(core.addInput(s) == "");
  }
  std::vector<std::string> share(const CMOOSMsg& m, double now = 1) {
    std::vector<std::string> notes;
    core.share(m, now, notes);
    return notes;
  }
  std::vector<CMOOSMsg> got() {
    std::lock_guard<std::mutex> lock(mutex);
    return imported;
  }

  InProcessTransport transport;
  ShareCore core;
  std::mutex mutex;
  std::vector<CMOOSMsg> imported;
};

CMOOSMsg from(const std::string& app, CMOOSMsg m) {
  m.m_sSrc = app;
  m.m_sOriginatingCommunity = "alpha";
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(each_type_arrives_with_its_source_and_time) {
  InProcessBus bus;
  Community alpha(bus, 1), bravo(bus, 2);
  alpha.output("src_name=SPEED, route=localhost:9201");
  alpha.output("REPORT->REPORT_IN:localhost:9201");
  alpha.output("src_name=BLOB, route=localhost:9201");
  bravo.input("route=localhost:9201");

  CMOOSMsg d = from("pHelmIvP", CMOOSMsg(MOOS_NOTIFY, "SPEED", 2.5, 1700000001.25));
  d.m_sSrcAux = "waypt_survey";
  alpha.share(d);
  alpha.share(from("pNodeReporter", CMOOSMsg(MOOS_NOTIFY, "REPORT", std::string("X=1"), 7.5)));
  const std::string blob("\0\1\2", 3);
  alpha.share(from("iSonar", CMOOSMsg(MOOS_NOTIFY, "BLOB", blob.data(), blob.size(), 8.0)));

  auto got = bravo.got();
  BOOST_REQUIRE(got.size() == 3u);
  BOOST_TEST(got[0].GetKey() == "SPEED");
  BOOST_TEST(got[0].IsDouble());
  BOOST_TEST(got[0].GetDouble() == 2.5);
  BOOST_TEST(got[0].GetSource() == "pHelmIvP");
  BOOST_TEST(got[0].GetSourceAux() == "waypt_survey");
  BOOST_TEST(got[0].GetCommunity() == "alpha");
  BOOST_TEST(got[0].GetTime() == 1700000001.25);
  BOOST_TEST(got[1].GetKey() == "REPORT_IN");
  BOOST_TEST(got[1].IsString());
  BOOST_TEST(got[1].GetString() == "X=1");
  BOOST_TEST(got[2].IsBinary());
  BOOST_TEST(got[2].GetString() == blob);
  BOOST_TEST(alpha.core.stats().sent == 3u);
  BOOST_TEST(bravo.core.stats().imported == 3u);
}

BOOST_AUTO_TEST_CASE(white_list_drops_other_names) {
  InProcessBus bus;
  Community alpha(bus, 1), bravo(bus, 2);
  alpha.output("src_name=DEPLOY, route=localhost:9201");
  alpha.output("src_name=NODE_REPORT, route=localhost:9201");
  bravo.input("route=localhost:9201, white_list=DEPLOY & MOOS_MANUAL_*");
  alpha.share(from("uPokeDB", CMOOSMsg(MOOS_NOTIFY, "DEPLOY", std::string("true"))));
  alpha.share(from("pNodeReporter", CMOOSMsg(MOOS_NOTIFY, "NODE_REPORT", std::string("x"))));
  auto got = bravo.got();
  BOOST_REQUIRE(got.size() == 1u);
  BOOST_TEST(got[0].GetKey() == "DEPLOY");
  BOOST_TEST(bravo.core.stats().white_listed == 1u);
}

BOOST_AUTO_TEST_CASE(a_name_shared_outwards_is_not_imported_back) {
  InProcessBus bus;
  Community alpha(bus, 1), bravo(bus, 2);
  // Both share X on one multicast channel and listen to it: no ping-pong.
  for (Community* c : {&alpha, &bravo}) {
    c->output("X->multicast_8");
    c->input("route=multicast_8");
  }
  alpha.share(from("pA", CMOOSMsg(MOOS_NOTIFY, "X", 1.0)));
  BOOST_TEST(bravo.got().empty());
  BOOST_TEST(alpha.got().empty());  // its own frame loops back too
  BOOST_TEST(bravo.core.stats().echoes == 1u);
  // A renamed share is not protected, as in the original.
  alpha.output("Y->Y2:multicast_8");
  alpha.share(from("pA", CMOOSMsg(MOOS_NOTIFY, "Y", 1.0)));
  BOOST_TEST(alpha.got().size() == 1u);
  BOOST_TEST(bravo.got().size() == 1u);
}

BOOST_AUTO_TEST_CASE(a_repeated_frame_is_imported_once) {
  InProcessBus bus;
  Community bravo(bus, 2);
  bravo.input("route=localhost:9201");
  InProcessTransport raw(bus);
  CMOOSMsg m = from("pA", CMOOSMsg(MOOS_NOTIFY, "X", 1.0, 5.0));
  const LcmEndpoint to = sendEndpoint(testRoute("localhost:9201"), {});
  std::string error;
  for (uint64_t seq : {1, 2, 2, 4, 3, 3}) raw.publish(to, encodeShareFrame(77, seq, m), error);
  BOOST_TEST(bravo.got().size() == 4u);
  const ShareStats s = bravo.core.stats();
  BOOST_TEST(s.duplicates == 2u);
  BOOST_TEST(s.late == 1u);
  BOOST_TEST(s.lost == 0u);
  // Not a frame at all.
  raw.publish(to, "hello", error);
  BOOST_TEST(bravo.core.stats().bad_frames == 1u);
}

BOOST_AUTO_TEST_CASE(point_frames_for_another_host_are_left_alone) {
  InProcessBus bus;
  Community vehicle(bus, 1, "10.0.0.1"), shore(bus, 2, "10.0.0.2"), other(bus, 3, "10.0.0.3");
  vehicle.output("src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=10.0.0.2:9200");
  shore.input("route=localhost:9200");
  other.input("route=localhost:9200");  // same port on another machine
  vehicle.share(
      from("pNodeReporter", CMOOSMsg(MOOS_NOTIFY, "NODE_REPORT_LOCAL", std::string("r"))));
  BOOST_TEST(shore.got().size() == 1u);
  BOOST_TEST(other.got().empty());
  BOOST_TEST(other.core.stats().not_ours == 1u);
}

BOOST_AUTO_TEST_CASE(messages_over_48_kB_are_not_forwarded) {
  InProcessBus bus;
  Community alpha(bus, 1), bravo(bus, 2);
  alpha.output("BIG->localhost:9201 & multicast_1");
  bravo.input("route=localhost:9201");
  auto notes = alpha.share(
      from("pA", CMOOSMsg(MOOS_NOTIFY, "BIG", std::string(kMaxShareMessageBytes, 'x'))));
  BOOST_REQUIRE(notes.size() == 1u);
  BOOST_TEST(notes[0] == "Message size exceeded payload size of 48 kB - not forwarding");
  BOOST_TEST(bus.published() == 0u);  // neither route
  BOOST_TEST(alpha.core.stats().too_big == 1u);
  alpha.share(from("pA", CMOOSMsg(MOOS_NOTIFY, "BIG", std::string(40000, 'x'))));
  BOOST_TEST(bravo.got().size() == 1u);
}

BOOST_AUTO_TEST_CASE(summaries_of_the_core) {
  InProcessBus bus;
  Community alpha(bus, 1);
  alpha.output("src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=192.168.7.8:9200");
  alpha.input("route=localhost:9201");
  alpha.input("route=multicast_8");
  BOOST_TEST(alpha.core.outputSummary() == "NODE_REPORT_LOCAL->NODE_REPORT:192.168.7.8:9200");
  BOOST_TEST(alpha.core.inputSummary() == "224.1.1.11:24468:multicast_8,localhost:9201");
  const std::string table = alpha.core.routingTable();
  BOOST_TEST(table.find("ROUTING INFORMATION (udpm)") != std::string::npos, table);
  BOOST_TEST(table.find("Listening on:\n  localhost:9201\n") != std::string::npos, table);
}

BOOST_AUTO_TEST_CASE(a_burst_travels_in_few_frames_and_arrives_in_order) {
  InProcessBus bus;
  Community alpha(bus, 1), bravo(bus, 2, "10.0.0.2");
  alpha.output("X->localhost:9201 & 10.0.0.2:9202");
  bravo.input("route=localhost:9201");
  bravo.input("route=localhost:9202");
  MOOSMSG_LIST mail;
  for (int i = 0; i < 120; ++i) mail.push_back(from("pA", CMOOSMsg(MOOS_NOTIFY, "X", double(i))));
  std::vector<std::string> notes;
  alpha.core.share(mail, 1, notes);
  // 62 bytes a message: all in one loopback frame (60 kB); 22 to a network frame (1400 B
  // with its 20-byte header), so 6 of those.
  const ShareStats s = alpha.core.stats();
  BOOST_TEST(s.sent == 240u);
  BOOST_TEST(s.frames_sent == 7u);
  auto got = bravo.got();
  BOOST_REQUIRE(got.size() == 240u);
  std::vector<double> values;
  for (const CMOOSMsg& m : got) values.push_back(m.GetDouble());
  for (size_t i = 0; i < 120; ++i) BOOST_TEST(values[i] == double(i));  // loopback frame first
  BOOST_TEST(bravo.core.stats().frames_received == s.frames_sent);
  BOOST_TEST(bravo.core.stats().lost == 0u);
}
