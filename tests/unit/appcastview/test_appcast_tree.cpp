#include <boost/test/unit_test.hpp>

#include "AppCastTree.h"
#include "appcast_samples.h"

BOOST_AUTO_TEST_CASE(nodes_and_apps_keep_the_order_first_heard) {
  AppCastTree tree;
  BOOST_TEST((tree.add(makeCast("shoreside", "pLogger", 1)) == AppCastTree::Added::NewNode));
  BOOST_TEST((tree.add(makeCast("abe", "pHelmIvP", 1)) == AppCastTree::Added::NewNode));
  BOOST_TEST((tree.add(makeCast("abe", "uSimMarineV22", 1)) == AppCastTree::Added::NewApp));
  BOOST_TEST((tree.add(makeCast("abe", "pHelmIvP", 2)) == AppCastTree::Added::Update));
  BOOST_TEST((tree.add(makeCast("shoreside", "pShare", 1)) == AppCastTree::Added::NewApp));
  BOOST_REQUIRE(tree.nodes().size() == 2u);
  BOOST_TEST(tree.nodes()[0].name == "shoreside");
  BOOST_TEST(tree.nodes()[1].name == "abe");
  BOOST_REQUIRE(tree.nodes()[1].apps.size() == 2u);
  BOOST_TEST(tree.nodes()[1].apps[0].name == "pHelmIvP");
  BOOST_TEST(tree.nodes()[1].apps[1].name == "uSimMarineV22");
  BOOST_TEST(tree.received() == 5u);
}

BOOST_AUTO_TEST_CASE(counts_are_appcasts_received_and_warnings_of_the_latest) {
  AppCastTree tree;
  tree.add(makeCast("abe", "pHelmIvP", 1, 2, 0));
  tree.add(makeCast("abe", "pHelmIvP", 2, 1, 3));
  tree.add(makeCast("abe", "pNodeReporter", 1, 4, 1));
  const AppCastTree::App* helm = tree.app("abe", "pHelmIvP");
  BOOST_REQUIRE(helm);
  BOOST_TEST(helm->received == 2u);
  BOOST_TEST(helm->configWarnings() == 1u);  // the latest appcast's, not a running total
  BOOST_TEST(helm->runWarnings() == 3u);
  BOOST_TEST(helm->latest.getIteration() == 2u);
  const AppCastTree::Node* abe = tree.node("abe");
  BOOST_REQUIRE(abe);
  BOOST_TEST(abe->received() == 3u);
  BOOST_TEST(abe->configWarnings() == 5u);
  BOOST_TEST(abe->runWarnings() == 4u);
  BOOST_TEST(!tree.app("abe", "pShare"));
  BOOST_TEST(!tree.node("ben"));
}

BOOST_AUTO_TEST_CASE(an_appcast_without_node_or_app_is_not_filed) {
  AppCastTree tree;
  AppCast nameless;
  nameless.setProcName("pHelmIvP");
  BOOST_TEST((tree.add(nameless) == AppCastTree::Added::Update));
  BOOST_TEST(tree.nodes().empty());
  BOOST_TEST(tree.received() == 0u);
}
