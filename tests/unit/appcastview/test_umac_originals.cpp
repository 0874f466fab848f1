// uMAC reading what the original apps posted: every APPCAST of the Alpha fixture log
// (../shared/fixtures/logs/alpha_warp10), as the original MOOS-IvP 24.8 serialised them.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "InProcessComms.h"
#include "UMAC.h"

BOOST_AUTO_TEST_CASE(every_appcast_of_the_alpha_log_is_filed_by_node_and_app) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE_MESSAGE(shared, "MOOSIVP_SHARED is not set");
  std::ifstream log(std::string(shared) + "/fixtures/logs/alpha_warp10/alpha_warp10.alog");
  BOOST_REQUIRE(log);

  UMAC app;
  InProcessComms comms("uMAC_1", "alpha");
  BOOST_REQUIRE(app.StartUp("uMAC_1", MissionFile::fromString("", "none.moos"), comms));
  comms.Connect();
  unsigned delivered = 0;
  std::string line;
  while (std::getline(log, line)) {
    std::istringstream cols(line);
    std::string time, var, source;
    if (!(cols >> time >> var >> source) || var != "APPCAST") continue;
    std::string value = line.substr(line.find("proc="));
    if (value.back() == ' ') value.pop_back();  // pLogger's trailing blank
    comms.Deliver("APPCAST", value, source);
    ++delivered;
  }
  app.Step();
  BOOST_TEST(delivered == 25u);
  BOOST_TEST(app.Tree().received() == delivered);  // every one parsed
  BOOST_REQUIRE(app.Tree().nodes().size() == 1u);
  std::vector<std::string> apps;
  for (const auto& a : app.Tree().nodes()[0].apps) apps.push_back(a.name);
  BOOST_TEST(
      apps == std::vector<std::string>({"uQueryDB", "uSimMarineV22", "pMarinePIDV22", "pHelmIvP",
                                        "uProcessWatch", "pNodeReporter", "pRealm"}),
      boost::test_tools::per_element());
  app.Type("ai");  // node alpha, then its seventh app (IDs a b c d f g i): pRealm
  const std::string screen = app.Screen();
  BOOST_TEST(screen.find("pRealm alpha") != std::string::npos, screen);
  BOOST_TEST(screen.find("MOOSDB Name: MOOSDB_alpha") != std::string::npos, screen);
}
