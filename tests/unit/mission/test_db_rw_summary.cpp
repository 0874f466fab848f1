#include <boost/test/unit_test.hpp>

#include "DBRWSummary.h"

BOOST_AUTO_TEST_CASE(parses_apps_with_their_reads_and_writes) {
  const auto apps = parseDBRWSummary(
      "pHelmIvP=DEPLOY:NAV_X&DESIRED_HEADING:IVPHELM_STATE,uPokeDB=&DEPLOY,pLogger=*&");
  BOOST_REQUIRE(apps.size() == 3u);
  BOOST_TEST(apps[0].app == "pHelmIvP");
  BOOST_TEST(apps[0].subscribes == (std::vector<std::string>{"DEPLOY", "NAV_X"}),
             boost::test_tools::per_element());
  BOOST_TEST(apps[0].publishes == (std::vector<std::string>{"DESIRED_HEADING", "IVPHELM_STATE"}),
             boost::test_tools::per_element());
  BOOST_TEST(apps[1].subscribes.empty());
  BOOST_TEST(apps[1].publishes == std::vector<std::string>{"DEPLOY"},
             boost::test_tools::per_element());
  BOOST_TEST(apps[2].publishes.empty());
}

BOOST_AUTO_TEST_CASE(garbage_gives_what_it_can) {
  BOOST_TEST(parseDBRWSummary("").empty());
  BOOST_TEST(parseDBRWSummary(",,,=&,").empty());
  const auto apps = parseDBRWSummary("justaname");
  BOOST_REQUIRE(apps.size() == 1u);
  BOOST_TEST(apps[0].app == "justaname");
}

BOOST_AUTO_TEST_CASE(random_text_never_breaks_it) {
  const std::string alphabet = "=&:,ab ";
  unsigned seed = 777;
  for (int n = 0; n < 20000; ++n) {
    std::string text;
    for (int i = 0, len = static_cast<int>(seed % 30); i < len; ++i) {
      seed = seed * 1103515245u + 12345u;
      text += alphabet[(seed >> 16) % alphabet.size()];
    }
    for (const AppReadWrite& app : parseDBRWSummary(text)) {
      BOOST_REQUIRE(!app.app.empty());
      for (const auto* names : {&app.subscribes, &app.publishes})
        for (const std::string& name : *names) BOOST_REQUIRE(!name.empty());
    }
  }
}
