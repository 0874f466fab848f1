#include <boost/test/unit_test.hpp>

#include "MACReport.h"
#include "TextContains.h"
#include "appcast_samples.h"

using moos::test::contains;

namespace {
std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

struct Fixture {
  AppCastTree tree;
  MACView view;
  Fixture() {
    tree.add(makeCast("shoreside", "pLogger", 1));
    tree.add(makeCast("abe", "pHelmIvP", 7, 1, 2, "Helm Decision\n"));
    tree.add(makeCast("abe", "pHelmIvP", 8, 1, 2, "Helm Decision\n"));
  }
};
}  // namespace

BOOST_FIXTURE_TEST_CASE(title_line_names_viewer_nodes_iteration_and_mode, Fixture) {
  const std::string text = macReport(tree, view, {"uMAC_4430", 6, false});
  const std::string title = firstLine(text);
  BOOST_TEST(title.rfind("uMAC_4430: Nodes (2)", 0) == 0u, title);
  BOOST_TEST(title.size() == AppCast::kBarWidth, title);
  BOOST_TEST(title.substr(title.size() - 10) == "(6) EVENTS");
  BOOST_TEST(contains(text, "\nTotal AppCasts: 3\n"), text);
  view.refresh = RefreshMode::Paused;
  BOOST_TEST(firstLine(macReport(tree, view, {"uMAC_4430", 6, false})).substr(61) == "PAUSED");
  // On a terminal the mode is in reverse video.
  BOOST_TEST(contains(macReport(tree, view, {"uMAC_4430", 6, true}), "\033[7mPAUSED\033[0m"));
}

BOOST_FIXTURE_TEST_CASE(nodes_table_has_ids_and_counts, Fixture) {
  const std::string text = macReport(tree, view, {"uMAC_1", 1, false});
  BOOST_TEST(contains(text,
                      "ID  Node       AC  CW  RW\n"
                      "--  ---------  --  --  --\n"
                      "a   shoreside  1   0   0\n"
                      "b   abe        2   1   2\n"),
             text);
  // A node with run warnings is flagged red on a terminal.
  BOOST_TEST(contains(macReport(tree, view, {"uMAC_1", 1, true}), "\033[31mb   abe"));
}

BOOST_FIXTURE_TEST_CASE(procs_table_lists_the_apps_of_the_picked_node, Fixture) {
  view.content = MACContent::Procs;
  view.node = "abe";
  const std::string text = macReport(tree, view, {"uMAC_1", 1, false});
  BOOST_TEST(firstLine(text).rfind("uMAC_1: Node: abe", 0) == 0u);
  BOOST_TEST(contains(text, "ID  App       AC  CW  RW\n"), text);
  BOOST_TEST(contains(text, "a   pHelmIvP  2   1   2\n"), text);
}

BOOST_FIXTURE_TEST_CASE(appcast_mode_shows_the_latest_appcast_as_the_app_prints_it, Fixture) {
  view.content = MACContent::AppCast;
  view.node = "abe";
  view.app = "pHelmIvP";
  const std::string text = macReport(tree, view, {"uMAC_1", 1, false});
  BOOST_TEST(contains(text, tree.app("abe", "pHelmIvP")->latest.getFormattedString()), text);
  BOOST_TEST(contains(text, "pHelmIvP abe"));
  BOOST_TEST(contains(text, "1/2(8)"));  // the latest, iteration 8
  view.app = "pShare";
  BOOST_TEST(contains(macReport(tree, view, {"uMAC_1", 1, false}), "No app selected"));
}

BOOST_FIXTURE_TEST_CASE(help_lists_the_keys, Fixture) {
  view.content = MACContent::Help;
  const std::string text = macReport(tree, view, {"uMAC_1", 1, false});
  BOOST_TEST(firstLine(text).rfind("uMAC_1: Help", 0) == 0u);
  for (const char* key : {"  n ", "  p ", "  h ", "  space, u ", "  e ", "  r ", "Ctrl-C"})
    BOOST_TEST(contains(text, key), key);
}
