// The pShare app through InProcessComms and the in-process share transport: the block's
// Output/Input lines (reverse order, the first error ends the rest), the command line,
// PSHARE_CMD, the summaries, forced AppTick, imports keeping their source, the appcast.
#include <boost/test/unit_test.hpp>

#include "InProcessComms.h"
#include "InProcessTransport.h"
#include "MOOSTime.h"
#include "MissionFile.h"
#include "PShare.h"

namespace {

std::string mission(const std::string& block) {
  return "TERM_REPORTING = false\nProcessConfig = pShare\n{\n" + block + "}\n";
}

struct Harness {
  explicit Harness(InProcessBus& bus, const std::string& community = "alpha")
      : comms("pShare", community),
        app([&bus](const TransportSettings&) -> std::unique_ptr<ShareTransport> {
          return std::make_unique<InProcessTransport>(bus);
        }) {}

  bool start(const std::string& block, const std::vector<std::string>& args = {}) {
    std::vector<std::string> argv{"pShare", "a.moos"};
    argv.insert(argv.end(), args.begin(), args.end());
    app.SetCommandLine(AppCommandLine::parse(argv));
    const bool ok = app.StartUp("pShare", MissionFile::fromString(mission(block), "a.moos"), comms);
    comms.Connect();
    app.Step();
    return ok;
  }
  std::string warnings() const {
    std::string text;
    for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
    return text;
  }
  bool subscribed(const std::string& var) const { return comms.Subscriptions().covers(var, "x"); }
  std::string lastPost(const std::string& var) const {
    auto posts = comms.PostedTo(var);
    return posts.empty() ? std::string("<none>") : posts.back().GetString();
  }

  InProcessComms comms;
  PShare app;
};

}  // namespace

BOOST_AUTO_TEST_CASE(block_outputs_are_subscribed_and_summarised) {
  InProcessBus bus;
  Harness h(bus);
  BOOST_REQUIRE(
      h.start("  AppTick = 2\n"
              "  Output = src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=127.0.0.1:9200\n"
              "  output = X->Y:127.0.0.1:9832 & multicast_8\n"
              "  Input  = route = 127.0.0.1:9201, white_list = DEPLOY & MOOS_MANUAL_OVERRIDE\n"
              "  INPUT  = route = multicast_8\n"));
  BOOST_TEST(h.warnings() == "");
  BOOST_TEST(h.subscribed("NODE_REPORT_LOCAL"));
  BOOST_TEST(h.subscribed("X"));
  BOOST_TEST(h.subscribed("PSHARE_CMD"));
  BOOST_TEST(h.lastPost("PSHARE_OUTPUT_SUMMARY") ==
             "NODE_REPORT_LOCAL->NODE_REPORT:127.0.0.1:9200, "
             "X->Y:127.0.0.1:9832 & X:224.1.1.11:24468:multicast_8");
  BOOST_TEST(h.lastPost("PSHARE_INPUT_SUMMARY") == "127.0.0.1:9201,224.1.1.11:24468:multicast_8");
  // The block's AppTick does not apply: 40 Hz, mail handled as it arrives.
  BOOST_TEST(h.app.GetAppFreq() == 40);
  BOOST_TEST(h.app.GetIterateMode() == 2);
}

BOOST_AUTO_TEST_CASE(an_error_ends_the_remaining_lines_which_are_read_last_first) {
  InProcessBus bus;
  Harness h(bus);
  h.start(
      "  Output = A->127.0.0.1:9201\n"
      "  Output = B->127.0.0.1\n"
      "  Output = C->127.0.0.1:9201\n"
      "  Input = route=127.0.0.1:9300\n");
  BOOST_TEST(h.subscribed("C"));   // last line, read first
  BOOST_TEST(!h.subscribed("A"));  // after the error: not read
  BOOST_TEST(h.lastPost("PSHARE_INPUT_SUMMARY") == "");
  BOOST_TEST(h.warnings().find("error: short hand failed to parse 127.0.0.1 not enough parts "
                               "in route") != std::string::npos,
             h.warnings());
}

BOOST_AUTO_TEST_CASE(bad_block_values_are_config_warnings) {
  InProcessBus bus;
  Harness h(bus);
  h.start("  multicast_base_port = 70000\n  transport = carrier_pigeon\n");
  BOOST_TEST(h.warnings().find("multicast_base_port must be a unsigned 16 bit number") !=
                 std::string::npos,
             h.warnings());
  BOOST_TEST(
      h.warnings().find("transport must be udpm, tcpq or tcpq://HOST:PORT") != std::string::npos,
      h.warnings());
}

BOOST_AUTO_TEST_CASE(command_line_shares_and_multicast_settings) {
  InProcessBus bus;
  Harness h(bus);
  h.start("  Output = Z->127.0.0.1:9201\n",
          {"-o=X->Y:127.0.0.1:9832,W->multicast_2", "-i=multicast_7,127.0.0.1:9205",
           "--multicast_base_port=30000", "--multicast_address=239.9.9.9"});
  BOOST_TEST(h.subscribed("X"));
  BOOST_TEST(h.subscribed("W"));
  BOOST_TEST(h.subscribed("Z"));
  BOOST_TEST(h.lastPost("PSHARE_INPUT_SUMMARY") == "127.0.0.1:9205,239.9.9.9:30007:multicast_7");
  BOOST_TEST(h.lastPost("PSHARE_OUTPUT_SUMMARY").find("W->W:239.9.9.9:30002:multicast_2") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_base_port_on_the_command_line_skips_the_rest_of_it) {
  InProcessBus bus;
  Harness h(bus);
  h.start("  Output = Z->127.0.0.1:9201\n", {"--multicast_base_port=-4", "-o=X->127.0.0.1:9832"});
  BOOST_TEST(!h.subscribed("X"));
  BOOST_TEST(h.subscribed("Z"));  // the block is still read
  BOOST_TEST(h.warnings().find("multicast_base_port must be a unsigned 16 bit number") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(pshare_cmd_adds_routes_at_run_time) {
  InProcessBus bus;
  Harness h(bus);
  h.start("");
  h.comms.Deliver("PSHARE_CMD",
                  "cmd=output, src_name=NODE_BROKER_PING_0, dest_name=NODE_BROKER_PING, "
                  "route=127.0.0.1:9300",
                  "uFldNodeBroker", MOOSTime());
  h.comms.Deliver("PSHARE_CMD", "cmd=input, route=127.0.0.1:9301", "uFldNodeBroker", MOOSTime());
  h.app.Step();
  BOOST_TEST(h.subscribed("NODE_BROKER_PING_0"));
  BOOST_TEST(h.lastPost("PSHARE_INPUT_SUMMARY") == "127.0.0.1:9301");
}

BOOST_AUTO_TEST_CASE(pshare_cmd_errors_and_stale_commands) {
  InProcessBus bus;
  Harness h(bus);
  h.start("");
  // Stamped before pShare started: a replayed old value, ignored.
  h.comms.Deliver("PSHARE_CMD", "cmd=output, src_name=OLD, route=127.0.0.1:9300", "x",
                  h.app.GetAppStartTime() - 10);
  h.comms.Deliver("PSHARE_CMD", "cmd=bridge, src_name=X, route=127.0.0.1:9300", "x", MOOSTime());
  h.app.Step();
  BOOST_TEST(!h.subscribed("OLD"));
  const auto runs = h.app.GetAppCast().getRunWarnings();
  BOOST_REQUIRE(runs.size() == 1u);
  BOOST_TEST(runs.front().text.find("oops failed to parse dynamic request: \"cmd=bridge - "
                                    "bridge was neither") == 0u,
             runs.front().text);
}

BOOST_AUTO_TEST_CASE(mail_goes_out_and_arrives_in_the_other_community_under_its_source) {
  InProcessBus bus;
  Harness alpha(bus, "alpha"), bravo(bus, "bravo");
  alpha.start("  Output = src_name=DEPLOY_ALL, dest_name=DEPLOY, route=127.0.0.1:9201\n");
  bravo.start("  Input = route=127.0.0.1:9201, white_list=DEPLOY\n");
  CMOOSMsg m(MOOS_NOTIFY, "DEPLOY_ALL", std::string("true"), 1234.5);
  m.SetSource("pMarineViewer");
  alpha.comms.Deliver(m);
  alpha.app.Step();
  auto got = bravo.comms.PostedTo("DEPLOY");
  BOOST_REQUIRE(got.size() == 1u);
  BOOST_TEST(got[0].GetString() == "true");
  BOOST_TEST(got[0].GetSource() == "pMarineViewer");
  BOOST_TEST(got[0].GetCommunity() == "alpha");
  BOOST_TEST(got[0].GetTime() == 1234.5);
}

BOOST_AUTO_TEST_CASE(appcast_only_once_a_viewer_asks) {
  InProcessBus bus;
  Harness h(bus);
  h.start("  Output = X->127.0.0.1:9201\n");
  BOOST_TEST(!h.app.MakeAppCast());  // the original posts none; nor do we, unasked
  h.comms.Deliver("APPCAST_REQ", "node=alpha,app=pShare,duration=3.0,key=uMAC,thresh=any", "uMAC",
                  MOOSTime());
  h.app.Step();
  auto cast = h.app.MakeAppCast();
  BOOST_REQUIRE(cast);
  const std::string text = cast->getFormattedString();
  BOOST_TEST(text.find("Transport: udpm") != std::string::npos, text);
  BOOST_TEST(text.find("X -> X on 127.0.0.1:9201") != std::string::npos, text);
  BOOST_TEST(text.find("Sent:     0 msgs in 0 frames") != std::string::npos, text);
}
