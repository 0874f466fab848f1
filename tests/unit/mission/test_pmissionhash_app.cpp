#include <boost/test/unit_test.hpp>
#include <regex>

#include "InProcessComms.h"
#include "PMissionHash.h"

namespace {
const std::regex kPosting(R"(mhash=\d{6}-\d{4}[A-Z]-[A-Z]{4}-[A-Z]{4},utc=\d+\.\d\d)");
}

BOOST_AUTO_TEST_CASE(posts_on_connect_and_again_every_30_s) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = pMissionHash\n{\n"
      "  mhash_short_var = MHASH_SHORT\n}\n";
  PMissionHash app;
  InProcessComms comms("pMissionHash", "shoreside");
  BOOST_REQUIRE(app.StartUp("pMissionHash", MissionFile::fromString(mission, "s.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  BOOST_TEST(comms.Subscriptions().has("DB_CLIENTS"));
  BOOST_TEST(comms.Subscriptions().has("RESET_MHASH"));
  comms.Connect();
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("MISSION_HASH").size() == 1u);
  const std::string posting = comms.PostedTo("MISSION_HASH")[0].GetString();
  BOOST_TEST(std::regex_match(posting, kPosting), posting);
  BOOST_TEST(comms.PostedTo("MHASH_SHORT")[0].GetString() == app.hash().shortForm());
  app.Step();
  BOOST_TEST(comms.PostedTo("MISSION_HASH").size() == 1u);  // not before 30 s have passed
  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->getFormattedString().find("MISSION_HASH=" + posting) != std::string::npos);
  BOOST_TEST(cast->getFormattedString().find("MHASH_SHORT=" + app.hash().shortForm()) !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(reset_makes_a_new_hash_and_a_viewer_is_warned_about) {
  PMissionHash app;
  InProcessComms comms("pMissionHash", "shoreside");
  // No block at all is normal for this app: no warning.
  BOOST_REQUIRE(app.StartUp("pMissionHash",
                            MissionFile::fromString("TERM_REPORTING = false\n", "s.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  comms.Connect();
  app.Step();
  comms.Deliver("RESET_MHASH", "true");
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("MISSION_HASH").size() == 2u);
  BOOST_TEST(comms.PostedTo("MISSION_HASH")[1].GetString() == app.hash().posting());
  BOOST_TEST(comms.PostedTo("MHASH_SHORT").empty());  // short form off by default
  comms.Deliver("DB_CLIENTS", "pMarineViewer,pMissionHash,");
  app.Step();
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);
  comms.Deliver("DB_CLIENTS", "pMarineViewer,pMissionHash,");
  app.Step();
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);  // one warning while it stays
  comms.Deliver("DB_CLIENTS", "pMissionHash,");
  app.Step();
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 0u);
}

BOOST_AUTO_TEST_CASE(short_var_equal_to_hash_var_is_refused) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = pMissionHash\n{\n"
      "  mission_hash_var = MHASH\n  mhash_short_var = MHASH\n}\n";
  PMissionHash app;
  InProcessComms comms("pMissionHash", "shoreside");
  BOOST_REQUIRE(app.StartUp("pMissionHash", MissionFile::fromString(mission, "s.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  comms.Connect();
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("MHASH").size() == 1u);
  BOOST_TEST(std::regex_match(comms.PostedTo("MHASH")[0].GetString(), kPosting));
}
