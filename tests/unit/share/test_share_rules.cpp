// pShare's routing rules (essentials.md §5.5-5.7): plain and renamed shares, wildcard and
// caret shares, frequency, duration, max_shares, restating a route, and the input side's
// white lists, listeners and summaries.
#include <boost/test/unit_test.hpp>

#include "InputTable.h"
#include "OutputTable.h"
#include "ShareTestResolver.h"

namespace {

ShareSpec spec(const std::string& line) {
  ShareRequest r = ShareRequestParser({}, testResolver()).output(line);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.error);
  return r.outputs.at(0);
}

// Every route of one Output line.
void addLine(OutputTable& t, const std::string& line, double now) {
  ShareRequest r = ShareRequestParser({}, testResolver()).output(line);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.error);
  for (const ShareSpec& s : r.outputs) t.add(s, now);
}

CMOOSMsg mail(const std::string& key, double value, const std::string& source = "pApp") {
  CMOOSMsg m(MOOS_NOTIFY, key, value, 1.0);
  m.SetSource(source);
  return m;
}

// Names of the sends one notification produces at `now`, marking them sent.
std::vector<std::string> sends(OutputTable& t, const CMOOSMsg& m, double now) {
  std::vector<std::string> notes, names;
  for (auto& f : t.route(m, now, notes)) {
    names.push_back(f.name + "@" + f.route->route.text());
    OutputTable::markSent(f, now);
  }
  return names;
}

using Names = std::vector<std::string>;

}  // namespace

BOOST_AUTO_TEST_CASE(plain_share_subscribes_once_and_renames) {
  OutputTable t;
  auto e =
      t.add(spec("src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=localhost:9201"), 0);
  BOOST_TEST(e.kind == OutputTable::Effect::Register);
  BOOST_TEST(e.var == "NODE_REPORT_LOCAL");
  e = t.add(spec("NODE_REPORT_LOCAL->multicast_8"), 0);
  BOOST_TEST(e.kind == OutputTable::Effect::None);  // already subscribed
  BOOST_TEST(sends(t, mail("NODE_REPORT_LOCAL", 1), 1) ==
             (Names{"NODE_REPORT@localhost:9201", "NODE_REPORT_LOCAL@multicast_8"}));
  BOOST_TEST(sends(t, mail("OTHER", 1), 1).empty());
  BOOST_TEST(t.sharesExactly("NODE_REPORT_LOCAL"));
  BOOST_TEST(!t.sharesExactly("NODE_REPORT"));
}

BOOST_AUTO_TEST_CASE(output_summary_as_the_original_posts_it) {
  OutputTable t;
  BOOST_TEST(t.summary() == "");
  addLine(t, "X->Y:localhost:9832 & multicast_8", 0);
  t.add(spec("src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=192.168.7.8:9200"), 0);
  BOOST_TEST(t.summary() ==
             "NODE_REPORT_LOCAL->NODE_REPORT:192.168.7.8:9200, "
             "X->Y:localhost:9832 & X:224.1.1.11:24468:multicast_8");
}

BOOST_AUTO_TEST_CASE(restating_a_route_renews_it_instead_of_adding_one) {
  OutputTable t;
  t.add(spec("src_name=X, route=localhost:9201, max_shares=1"), 0);
  BOOST_TEST(sends(t, mail("X", 1), 1).size() == 1u);
  BOOST_TEST(sends(t, mail("X", 2), 2).empty());  // max_shares reached
  t.add(spec("src_name=X, route=localhost:9201, max_shares=2"), 3);
  BOOST_TEST(t.routeCount() == 1u);
  BOOST_TEST(sends(t, mail("X", 3), 4).size() == 1u);
  BOOST_TEST(sends(t, mail("X", 4), 5).size() == 1u);
  BOOST_TEST(sends(t, mail("X", 5), 6).empty());
  // Another name on the same route is another route.
  t.add(spec("src_name=X, dest_name=Z, route=localhost:9201"), 7);
  BOOST_TEST(t.routeCount() == 2u);
}

BOOST_AUTO_TEST_CASE(frequency_limits_sends_per_route) {
  OutputTable t;
  addLine(t, "X->localhost:9201@2 & multicast_1", 0);
  BOOST_TEST(sends(t, mail("X", 1), 10.0).size() == 2u);
  BOOST_TEST(sends(t, mail("X", 1), 10.2) == (Names{"X@multicast_1"}));  // 0.2 s < 1/2 s
  BOOST_TEST(sends(t, mail("X", 1), 10.5).size() == 2u);
}

BOOST_AUTO_TEST_CASE(duration_ends_a_route_and_restating_restarts_its_clock) {
  OutputTable t;
  t.add(spec("src_name=X, route=localhost:9201, duration=10"), 100);
  BOOST_TEST(sends(t, mail("X", 1), 105).size() == 1u);
  BOOST_TEST(sends(t, mail("X", 1), 111).empty());
  auto e = t.add(spec("src_name=X, route=localhost:9201, duration=10"), 120);
  BOOST_TEST(e.kind == OutputTable::Effect::None);
  BOOST_TEST(sends(t, mail("X", 1), 125).size() == 1u);
}

BOOST_AUTO_TEST_CASE(duration_zero_restated_shares_the_current_value_once) {
  OutputTable t;
  // A brand-new route with duration 0 is inactive at once.
  t.add(spec("src_name=X, route=localhost:9201, duration=0"), 0);
  BOOST_TEST(sends(t, mail("X", 1), 0).empty());
  // Restated: re-subscribe (the DB re-delivers the value), which goes out exactly once.
  auto e = t.add(spec("src_name=X, route=localhost:9201, duration=0"), 5);
  BOOST_TEST(e.kind == OutputTable::Effect::Reregister);
  BOOST_TEST(sends(t, mail("X", 1), 5).size() == 1u);
  BOOST_TEST(sends(t, mail("X", 2), 6).empty());
}

BOOST_AUTO_TEST_CASE(wildcard_share_creates_a_route_per_variable_with_a_prefix) {
  OutputTable t;
  auto e = t.add(spec("src_name=NAV_*, dest_name=V1_, route=localhost:9201"), 0);
  BOOST_TEST(e.kind == OutputTable::Effect::WildcardRegister);
  BOOST_TEST(e.var == "NAV_*");
  BOOST_TEST(e.app_pattern == "*");
  std::vector<std::string> notes;
  auto f = t.route(mail("NAV_X", 1), 0, notes);
  BOOST_REQUIRE(f.size() == 1u);
  BOOST_TEST(f[0].name == "V1_NAV_X");
  BOOST_REQUIRE(notes.size() == 1u);
  BOOST_TEST(notes[0] == "dynamically creating outgoing route : NAV_X->V1_NAV_X on localhost:9201");
  notes.clear();
  t.route(mail("NAV_X", 2), 1, notes);
  BOOST_TEST(notes.empty());  // created once
  BOOST_TEST(t.route(mail("DEPTH", 2), 1, notes).empty());
  // Dynamically created routes are not exact subscriptions: no echo protection.
  BOOST_TEST(!t.sharesExactly("NAV_X"));
}

BOOST_AUTO_TEST_CASE(wildcard_app_pattern_and_default_names) {
  OutputTable t;
  auto e = t.add(spec("src_name=*:pNodeRep*, route=localhost:9201"), 0);
  BOOST_TEST(e.var == "*");
  BOOST_TEST(e.app_pattern == "pNodeRep*");
  std::vector<std::string> notes;
  BOOST_TEST(t.route(mail("NODE_REPORT_LOCAL", 1, "pHelmIvP"), 0, notes).empty());
  auto f = t.route(mail("NODE_REPORT_LOCAL", 1, "pNodeReporter"), 0, notes);
  BOOST_REQUIRE(f.size() == 1u);
  BOOST_TEST(f[0].name == "NODE_REPORT_LOCAL");  // no dest_name: same name
  // A dest_name with wildcard characters is taken as empty.
  OutputTable u;
  u.add(spec("src_name=A*, dest_name=B*, route=localhost:9201"), 0);
  BOOST_TEST(u.route(mail("AX", 1), 0, notes).at(0).name == "AX");
}

BOOST_AUTO_TEST_CASE(caret_forwards_the_part_the_star_matched) {
  OutputTable t;
  t.add(spec("*_X->^:localhost:9201"), 0);
  t.add(spec("B_*->^:localhost:9202"), 0);
  std::vector<std::string> notes;
  BOOST_TEST(t.route(mail("A_X", 1), 0, notes).at(0).name == "A");
  BOOST_TEST(t.route(mail("B_Y", 1), 0, notes).at(0).name == "Y");
  // Two stars: no caret renaming; the '^' is then an unusable name, so the name stays.
  OutputTable u;
  u.add(spec("*_*->^:localhost:9201"), 0);
  BOOST_TEST(u.route(mail("A_X", 1), 0, notes).at(0).name == "A_X");
}

BOOST_AUTO_TEST_CASE(routing_table_lists_standard_and_wildcard_routes) {
  OutputTable t;
  t.add(spec("X->Y:localhost:9832@2"), 0);
  t.add(spec("src_name=NAV_*, route=multicast_8"), 0);
  const std::string d = t.describe();
  BOOST_TEST(d.find("Standard Routes:\n  X -> Y on localhost:9832 @2Hz\n") != std::string::npos, d);
  BOOST_TEST(d.find("Wildcard Routes:\n  NAV_*:* -> (same) on multicast_8\n") != std::string::npos,
             d);
}

BOOST_AUTO_TEST_CASE(white_list_admits_matching_names_only) {
  InputRoute in{testRoute("localhost:9201"), {"DEPLOY", "MOOS_MANUAL_*", "NODE_?"}};
  BOOST_TEST(in.admits("DEPLOY"));
  BOOST_TEST(in.admits("MOOS_MANUAL_OVERRIDE"));
  BOOST_TEST(in.admits("NODE_A"));
  BOOST_TEST(!in.admits("NODE_REPORT"));
  BOOST_TEST(!in.admits("deploy"));  // case matters
  const InputRoute open{testRoute("localhost:9201"), {}};
  BOOST_TEST(open.admits("ANYTHING"));
}

BOOST_AUTO_TEST_CASE(second_listener_on_a_port_is_refused) {
  InputTable t;
  BOOST_TEST(t.add(testRoute("localhost:9201"), {}) == "");
  BOOST_TEST(t.add(testRoute("192.168.1.5:9201"), {}) ==
             "Error ::Listener already listening on 192.168.1.5:9201");
  BOOST_TEST(t.add(testRoute("multicast_8"), {}) == "");
  BOOST_TEST(t.add(testRoute("multicast_8"), {}) ==
             "Error ::Listener already listening on 224.1.1.11:24468:multicast_8");
}

BOOST_AUTO_TEST_CASE(inputs_match_frames_by_port_and_host) {
  InputTable t;
  t.add(testRoute("localhost:9201"), {});
  t.add(testRoute("multicast_8"), {});
  BOOST_TEST(t.find("127.0.0.1", 9201, true) != nullptr);
  BOOST_TEST(t.find("10.0.0.2", 9201, true) != nullptr);   // any address of this machine
  BOOST_TEST(t.find("10.0.0.3", 9201, false) == nullptr);  // another machine's frame
  BOOST_TEST(t.find("127.0.0.1", 9202, true) == nullptr);
  BOOST_TEST(t.find("224.1.1.11", 24468, false) != nullptr);
  BOOST_TEST(t.find("224.1.1.12", 24468, false) == nullptr);
}

BOOST_AUTO_TEST_CASE(input_summary_sorted_by_host_then_port) {
  InputTable t;
  t.add(testRoute("localhost:9480"), {});
  t.add(testRoute("multicast_8"), {});
  t.add(testRoute("192.168.1.22:9200"), {});
  t.add(testRoute("localhost:9300"), {});
  BOOST_TEST(t.summary() ==
             "192.168.1.22:9200,224.1.1.11:24468:multicast_8,localhost:9300,localhost:9480");
}
