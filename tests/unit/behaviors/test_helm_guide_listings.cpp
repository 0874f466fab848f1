#include <boost/test/unit_test.hpp>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "ModeSet.h"

namespace {

// The .bhv text of a listing in the users guide: the code lines between `first` and
// `last` (1-based file lines) without the fences and the listing's own line numbers.
std::string guideListing(int first, int last) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  std::ifstream in(std::string(shared ? shared : "../shared") + "/spec/users-guide.txt");
  BOOST_REQUIRE(in);
  std::string line, text;
  bool in_code = false;
  for (int n = 1; std::getline(in, line) && n <= last; ++n) {
    if (n < first) continue;
    if (line.rfind("```", 0) == 0) {
      in_code = !in_code;
      continue;
    }
    if (!in_code) continue;
    size_t i = 0;
    while (i < line.size() && line[i] == ' ') ++i;
    const size_t digits = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    text += (i > digits ? line.substr(i) : line) + "\n";
  }
  return text;
}

BehaviorFile parse(const std::string& text) {
  BehaviorFile file;
  BehaviorFileReader(file).readText(text, "listing.bhv");
  for (const auto& p : file.problems) BOOST_ERROR(p.describe());
  return file;
}

// Configures a helm (Alpha's domain) with this build's behaviors; returns its problems.
std::vector<std::string> configure(const BehaviorFile& file) {
  static BehaviorRegistry registry;
  static bool loaded = false;
  if (!loaded) {
    LibraryLoadReport report;
    loadBehaviorDirectory(std::getenv("IVP_BEHAVIOR_DIRS"), registry, report);
    loaded = true;
  }
  HelmOptions o;
  o.domain.addDomain("course", 0, 359, 360);
  o.domain.addDomain("speed", 0, 4, 41);
  HelmEngine helm(o, registry);
  helm.configure(file);
  return helm.getConfigProblems();
}

std::string mode(const BehaviorFile& file,
                 const std::vector<std::pair<std::string, std::string>>& vals) {
  ModeSet modes;
  std::vector<FileProblem> problems;
  modes.build(file.modes, problems);
  BOOST_REQUIRE(problems.empty());
  LogicValueMap vars;
  for (const auto& [k, v] : vals) vars.set(k, v);
  return modes.evaluate(vars)["MODE"];
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_listing_3_1) {
  const auto f = parse(guideListing(1413, 1461));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 2u);
  BOOST_CHECK_EQUAL(f.initializations.size(), 2u);
  BOOST_CHECK(configure(f).empty());
  BOOST_CHECK(configure(parse(guideListing(5364, 5410))).empty());  // Listing 16.1
}

BOOST_AUTO_TEST_CASE(bravo_listing_6_1_and_its_modes) {
  const auto f = parse(guideListing(2552, 2607));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 2u);
  BOOST_REQUIRE_EQUAL(f.modes.size(), 2u);
  BOOST_CHECK(configure(f).empty());
  BOOST_CHECK_EQUAL(mode(f, {{"DEPLOY", "false"}, {"RETURN", "false"}}), "INACTIVE");
  BOOST_CHECK_EQUAL(mode(f, {{"DEPLOY", "true"}, {"RETURN", "false"}}), "ACTIVE:SURVEYING");
  BOOST_CHECK_EQUAL(mode(f, {{"DEPLOY", "true"}, {"RETURN", "true"}}), "ACTIVE:RETURNING");
}

BOOST_AUTO_TEST_CASE(charlie_mode_excerpt) {
  const auto f = parse(guideListing(5548, 5567));
  BOOST_REQUIRE_EQUAL(f.modes.size(), 3u);
  BOOST_CHECK_EQUAL(
      mode(
          f,
          {{"DEPLOY", "true"}, {"LOITER", "true"}, {"RETURN", "false"}, {"STATION_KEEP", "false"}}),
      "ACTIVE:LOITERING");
  BOOST_CHECK_EQUAL(mode(f, {{"DEPLOY", "true"}, {"STATION_KEEP", "true"}}),
                    "ACTIVE:STATION-KEEPING");
}

BOOST_AUTO_TEST_CASE(updates_listing_7_2) {
  const auto f = parse(guideListing(2960, 2974));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK(configure(f).empty());
}

// Alder's SimpleWaypoint (the guide's own example, not a plugin here) parses; Echo's
// BearingLine (Listing 19.1) and Kilo's TestFailure (Listing 20.3) configure cleanly.
BOOST_AUTO_TEST_CASE(alder_echo_kilo_listings_parse) {
  auto f = parse(guideListing(4959, 5000));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 2u);
  BOOST_CHECK_EQUAL(f.behaviors[0].type, "BHV_SimpleWaypoint");
  BOOST_CHECK_EQUAL(f.behaviors[1].params.size(), 9u);
  f = parse(guideListing(5949, 5967));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK_EQUAL(f.behaviors[0].type, "BHV_BearingLine");
  BOOST_CHECK_EQUAL(f.behaviors[0].params.size(), 6u);
  BOOST_CHECK(configure(f).empty());
  f = parse(guideListing(6198, 6211));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK_EQUAL(f.behaviors[0].params.back().value, "hang,3");
  BOOST_CHECK(configure(f).empty());
}

// StationKeep: the chapter's example block (Listing 35.15, every parameter with its
// default and the visual hints) and Charlie's block as ch. 17 prints it (Listing 17.2).
BOOST_AUTO_TEST_CASE(stationkeep_listings_35_15_and_17_2) {
  auto f = parse(guideListing(8398, 8428));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK_EQUAL(f.behaviors[0].params.size(), 18u);
  BOOST_CHECK(configure(f).empty());
  f = parse(guideListing(5661, 5679));
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK(configure(f).empty());
}
