// Bridges, qbridge and the $V/$v/$N macros (users guide 94.2.3-94.2.5).
#include <boost/test/unit_test.hpp>

#include "BridgeSpec.h"

BOOST_AUTO_TEST_CASE(bridge_alias_defaults_to_the_source) {
  std::string why;
  auto a = BridgeSpec::parse("src=VIEW_POLYGON", why);
  BOOST_REQUIRE(a);
  BOOST_TEST(a->alias == "VIEW_POLYGON");
  auto b = BridgeSpec::parse("src = NODE_REPORT_LOCAL,  alias=NODE_REPORT", why);
  BOOST_REQUIRE(b);
  BOOST_TEST(b->src == "NODE_REPORT_LOCAL");
  BOOST_TEST(b->alias == "NODE_REPORT");
  BOOST_TEST(!BridgeSpec::parse("alias=X", why));
  BOOST_TEST(!BridgeSpec::parse("src=X, dest=Y", why));
  BOOST_TEST(why.find("dest") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(qbridge_is_the_all_and_per_vehicle_pair) {
  std::string why;
  auto q = qbridgeSpecs("DEPLOY, RETURN", why);
  BOOST_REQUIRE(q);
  BOOST_REQUIRE_EQUAL(q->size(), 4u);
  BOOST_TEST((*q)[0].src == "DEPLOY_ALL");
  BOOST_TEST((*q)[0].alias == "DEPLOY");
  BOOST_TEST((*q)[1].src == "DEPLOY_$V");
  BOOST_TEST((*q)[3].src == "RETURN_$V");
  BOOST_TEST((*q)[3].alias == "RETURN");
}

// 94.2.4: $V upper case, $v as given, $N the count of nodes accepted; only in src.
BOOST_AUTO_TEST_CASE(macros_expand_per_node) {
  BOOST_TEST(expandBridgeSrc("DEPLOY_$V", "gilda", 1) == "DEPLOY_GILDA");
  BOOST_TEST(expandBridgeSrc("deploy_$v", "gilda", 1) == "deploy_gilda");
  BOOST_TEST(expandBridgeSrc("LOITER_$N", "ike", 3) == "LOITER_3");
  BOOST_TEST(expandBridgeSrc("DEPLOY_ALL", "ike", 3) == "DEPLOY_ALL");
}

BOOST_AUTO_TEST_CASE(a_bridge_is_requested_once) {
  std::vector<BridgeSpec> list{{"APPCAST", "APPCAST"}};
  appendUniqueBridges(list, {{"APPCAST", "APPCAST"}, {"REALMCAST", "REALMCAST"}});
  BOOST_REQUIRE_EQUAL(list.size(), 2u);
  BOOST_TEST(list[1].src == "REALMCAST");
}
