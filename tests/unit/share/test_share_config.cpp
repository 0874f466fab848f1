// pShare's configuration forms as users write them (essentials.md §5.2-5.4, §5.7): routes,
// the long and short Output forms, Input, -o/-i lists and PSHARE_CMD, with the original's
// error messages.
#include <boost/test/unit_test.hpp>

#include "ShareRequest.h"
#include "ShareTestResolver.h"

namespace {

ShareRequestParser parser(MulticastSettings mc = {}) { return {mc, testResolver()}; }

}  // namespace

BOOST_AUTO_TEST_CASE(point_routes_keep_the_host_as_written_and_resolve_it) {
  RouteParse p = parseRoute("localhost:9201", {}, testResolver());
  BOOST_REQUIRE(p.route);
  BOOST_TEST(!p.route->isMulticast());
  BOOST_TEST(p.route->host == "localhost");
  BOOST_TEST(p.route->ip == "127.0.0.1");
  BOOST_TEST(p.route->port == 9201);
  BOOST_TEST(p.route->isLoopback());
  BOOST_TEST(p.route->text() == "localhost:9201");

  p = parseRoute("192.168.1.5:9200", {}, testResolver());
  BOOST_REQUIRE(p.route);
  BOOST_TEST(p.route->ip == "192.168.1.5");
  BOOST_TEST(!p.route->isLoopback());
}

BOOST_AUTO_TEST_CASE(multicast_channels_are_the_group_on_base_port_plus_n) {
  RouteParse p = parseRoute("multicast_8", {}, testResolver());
  BOOST_REQUIRE(p.route);
  BOOST_TEST(p.route->isMulticast());
  BOOST_TEST(p.route->ip == "224.1.1.11");
  BOOST_TEST(p.route->port == 24468);
  BOOST_TEST(p.route->channel == 8u);
  BOOST_TEST(p.route->summaryText() == "224.1.1.11:24468:multicast_8");

  p = parseRoute("multicast_3", {"239.1.2.3", 30000}, testResolver());
  BOOST_REQUIRE(p.route);
  BOOST_TEST(p.route->ip == "239.1.2.3");
  BOOST_TEST(p.route->port == 30003);
}

BOOST_AUTO_TEST_CASE(bad_routes_say_what_the_original_says) {
  BOOST_TEST(parseRoute("nosuchhost:9200", {}, testResolver()).error ==
             "failed name lookup on nosuchhost");
  BOOST_TEST(parseRoute("localhost:ninety", {}, testResolver()).error ==
             "IPV4Address::IPV4Address localhost:ninety is not of host:port format");
  BOOST_TEST(parseRoute("localhost", {}, testResolver()).error ==
             "IPV4Address::IPV4Address localhost is not of host:port format");
  BOOST_TEST(!parseRoute("multicast_x", {}, testResolver()).error.empty());
}

BOOST_AUTO_TEST_CASE(long_form_output_with_rename) {
  ShareRequest r =
      parser().output("src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=192.168.1.5:9200");
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.outputs.size() == 1u);
  BOOST_TEST(r.outputs[0].src_name == "NODE_REPORT_LOCAL");
  BOOST_TEST(r.outputs[0].dest_name == "NODE_REPORT");
  BOOST_TEST(r.outputs[0].route.text() == "192.168.1.5:9200");
  BOOST_TEST(r.outputs[0].frequency == 0);
  BOOST_TEST(!r.outputs[0].duration);
  BOOST_TEST(!r.outputs[0].max_shares);
}

BOOST_AUTO_TEST_CASE(long_form_with_several_routes_and_limits) {
  ShareRequest r = parser().output(
      "src_name = X, route = localhost:9201 & multicast_8, frequency = 2, duration = 30, "
      "max_shares = 5");
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.outputs.size() == 2u);
  BOOST_TEST(r.outputs[0].route.text() == "localhost:9201");
  BOOST_TEST(r.outputs[1].route.text() == "multicast_8");
  for (const ShareSpec& s : r.outputs) {
    BOOST_TEST(s.dest_name.empty());
    BOOST_TEST(s.frequency == 2);
    BOOST_TEST(*s.duration == 30);
    BOOST_TEST(*s.max_shares == 5u);
  }
}

BOOST_AUTO_TEST_CASE(long_form_missing_fields) {
  BOOST_TEST(parser().output("dest_name=Y, route=localhost:9201").error ==
             "ProcessIOConfigurationString \"src_name\" is a required field");
  BOOST_TEST(parser().input("white_list=A").error ==
             "ProcessIOConfigurationString \"route\" is a required field");
  BOOST_TEST(parser().output("src_name=X, route=").error ==
             "ProcessIOConfigurationString \"route\" is a required field");
  BOOST_TEST(parser().output("src_name=X, route=localhost:9201, duration=soon").error ==
             "\"duration\" must be a number >= 0, not \"soon\"");
}

BOOST_AUTO_TEST_CASE(long_form_line_is_all_or_nothing) {
  ShareRequest r = parser().output("src_name=X, route=localhost:9201 & nowhere:9202");
  BOOST_TEST(r.error == "failed name lookup on nowhere");
  BOOST_TEST(r.outputs.empty());
}

BOOST_AUTO_TEST_CASE(unknown_keys_warn_but_do_not_fail) {
  ShareRequest r = parser().output("src_name=X, route=localhost:9201, whitelist=A");
  BOOST_TEST(r.ok());
  BOOST_REQUIRE(r.warnings.size() == 1u);
  BOOST_TEST(r.warnings[0] == "unknown field \"whitelist\" ignored");
}

BOOST_AUTO_TEST_CASE(short_form_routes_renames_and_frequencies) {
  ShareRequest r = parser().output("X->Y:localhost:9832 & multicast_8");
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.outputs.size() == 2u);
  BOOST_TEST(r.outputs[0].src_name == "X");
  BOOST_TEST(r.outputs[0].dest_name == "Y");
  BOOST_TEST(r.outputs[0].route.text() == "localhost:9832");
  BOOST_TEST(r.outputs[1].dest_name.empty());
  BOOST_TEST(r.outputs[1].route.text() == "multicast_8");

  r = parser().output("A->B:multicast_3@4 & localhost:9000@fast");
  BOOST_REQUIRE(r.ok());
  BOOST_TEST(r.outputs[0].dest_name == "B");
  BOOST_TEST(r.outputs[0].route.channel == 3u);
  BOOST_TEST(r.outputs[0].frequency == 4);
  BOOST_TEST(r.outputs[1].dest_name.empty());
  BOOST_TEST(r.outputs[1].frequency == 0);  // non-numeric: unlimited
}

BOOST_AUTO_TEST_CASE(short_form_errors) {
  BOOST_TEST(parser().output("X->localhost").error ==
             "error: short hand failed to parse localhost not enough parts in route");
  BOOST_TEST(parser().output("X->a:b:localhost:9000").error ==
             "error: short hand failed to parse a:b:localhost:9000 too many parts to the route");
  BOOST_TEST(parser().output("X->a:b:multicast_8").error ==
             "error: short hand failed to parse a:b:multicast_8 too many parts to the route");
  // A single '>' is not the separator.
  BOOST_TEST(!parser().output("X>Y:localhost:9000").ok());
}

BOOST_AUTO_TEST_CASE(route_in_the_text_selects_the_long_form) {
  // "Route" in any supported case makes it the long form, so this short-looking line fails
  // for want of src_name, as in the original.
  BOOST_TEST(parser().output("ROUTE_X->localhost:9000").ok());
  BOOST_TEST(parser().output("Route_X->localhost:9000").error ==
             "ProcessIOConfigurationString \"src_name\" is a required field");
}

BOOST_AUTO_TEST_CASE(input_long_form_with_white_list) {
  ShareRequest r =
      parser().input("route = localhost:9201, white_list = DEPLOY & MOOS_MANUAL_OVERRIDE");
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.inputs.size() == 1u);
  BOOST_TEST(r.inputs[0].route.text() == "localhost:9201");
  BOOST_TEST(r.inputs[0].white_list ==
             (std::vector<std::string>{"DEPLOY", "MOOS_MANUAL_OVERRIDE"}));

  r = parser().input("route = multicast_8 & localhost:9202");
  BOOST_REQUIRE(r.inputs.size() == 2u);
  BOOST_TEST(r.inputs[0].route.isMulticast());
  BOOST_TEST(r.inputs[1].route.port == 9202);
  // Without "route=" an input is an error.
  BOOST_TEST(parser().input("localhost:9201").error ==
             "ProcessIOConfigurationString \"route\" is a required field");
}

BOOST_AUTO_TEST_CASE(command_line_lists) {
  ShareRequest o = parser().shortOutputs("X->Y:localhost:9832, Z->multicast_2");
  BOOST_REQUIRE(o.ok());
  BOOST_REQUIRE(o.outputs.size() == 2u);
  BOOST_TEST(o.outputs[1].src_name == "Z");
  ShareRequest i = parser().shortInputs("multicast_7,localhost:9201");
  BOOST_REQUIRE(i.ok());
  BOOST_REQUIRE(i.inputs.size() == 2u);
  BOOST_TEST(i.inputs[0].route.channel == 7u);
  BOOST_TEST(i.inputs[1].route.port == 9201);
}

BOOST_AUTO_TEST_CASE(pshare_cmd_output_and_input) {
  ShareRequest r = parser().command(
      "cmd=output,src_name=NODE_REPORT_LOCAL,dest_name=NODE_REPORT,route=18.11.4.23:9200");
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.outputs.size() == 1u);
  BOOST_TEST(r.outputs[0].dest_name == "NODE_REPORT");
  BOOST_TEST(r.outputs[0].route.ip == "18.11.4.23");
  r = parser().command("cmd=input, route=localhost:9300, white_list=DEPLOY");
  BOOST_REQUIRE(r.inputs.size() == 1u);
  BOOST_TEST(r.inputs[0].white_list.at(0) == "DEPLOY");
}

BOOST_AUTO_TEST_CASE(pshare_cmd_errors) {
  BOOST_TEST(parser().command("cmd=share,src_name=X,route=localhost:9200").error ==
             "oops failed to parse dynamic request: \"cmd=share - share was neither "
             "\"output\" or \"input\"\"");
  BOOST_TEST(parser().command("src_name=X,route=localhost:9200").error ==
             "oops failed to parse dynamic request: \"cmd= -  was neither \"output\" or "
             "\"input\"\"");
  BOOST_TEST(parser().command("cmd=output,route=localhost:9200").error ==
             "oops failed to parse dynamic request: \"ProcessIOConfigurationString "
             "\"src_name\" is a required field\"");
}
