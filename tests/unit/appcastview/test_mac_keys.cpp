#include <boost/test/unit_test.hpp>

#include "MACKeys.h"
#include "appcast_samples.h"

namespace {
struct Fixture {
  AppCastTree tree;
  MACView view;
  MACKeys keys{view, tree};
  Fixture() {
    tree.add(makeCast("shoreside", "pLogger", 1));
    tree.add(makeCast("abe", "pHelmIvP", 1));
    tree.add(makeCast("abe", "uSimMarineV22", 1));
  }
};
}  // namespace

BOOST_FIXTURE_TEST_CASE(node_id_then_app_id_shows_that_appcast, Fixture) {
  BOOST_TEST((view.content == MACContent::Nodes));
  BOOST_TEST(keys.onKey('b'));  // abe, the second node heard
  BOOST_TEST((view.content == MACContent::Procs));
  BOOST_TEST(view.node == "abe");
  BOOST_TEST(keys.onKey('b'));  // uSimMarineV22, abe's second app
  BOOST_TEST((view.content == MACContent::AppCast));
  BOOST_TEST(view.app == "uSimMarineV22");
  BOOST_TEST(keys.onKey('a'));  // while an appcast shows, IDs pick another app of the node
  BOOST_TEST(view.app == "pHelmIvP");
}

BOOST_FIXTURE_TEST_CASE(p_n_h_move_between_modes, Fixture) {
  keys.onKey('p');  // no node picked yet: the nodes to pick from
  BOOST_TEST((view.content == MACContent::Nodes));
  keys.onKey('a');
  keys.onKey('a');
  BOOST_TEST((view.content == MACContent::AppCast));
  keys.onKey('p');
  BOOST_TEST((view.content == MACContent::Procs));
  keys.onKey('h');
  BOOST_TEST((view.content == MACContent::Help));
  keys.onKey('h');
  BOOST_TEST((view.content == MACContent::Procs));
  keys.onKey('n');
  BOOST_TEST((view.content == MACContent::Nodes));
  keys.onKey('b');  // another node: its app is not picked yet
  BOOST_TEST(view.node == "abe");
  BOOST_TEST(view.app.empty());
}

BOOST_FIXTURE_TEST_CASE(refresh_keys_and_unknown_ids, Fixture) {
  keys.onKey(' ');
  BOOST_TEST((view.refresh == RefreshMode::Paused));
  keys.onKey('r');
  BOOST_TEST((view.refresh == RefreshMode::Streaming));
  keys.onKey('u');
  BOOST_TEST((view.refresh == RefreshMode::Paused));
  keys.onKey('e');
  BOOST_TEST((view.refresh == RefreshMode::Events));
  BOOST_TEST(!keys.onKey('z'));  // no twentieth node
  BOOST_TEST((view.content == MACContent::Nodes));
  keys.onKey('h');
  BOOST_TEST(!keys.onKey('a'));  // IDs mean nothing on the help screen
}
