#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "MissionFile.h"

// The worked example of essentials.md §1.3.
const char* kExample = R"(ServerPort   =  9001   // trailing comment
define: DIR = /tmp/logs
processconfig = PLOGGER
{
  AppTick   = 8
  apptick   = 9
  PATH      = ${DIR}
  quoted    = "a // b"   // real comment
  spaced    = hello big   world
  [section]
  empty =
  Log = NAV_X @ 0 NOSYNC
}
)";

BOOST_AUTO_TEST_CASE(worked_example_of_the_reference_reader) {
  MissionFile f = MissionFile::fromString(kExample, "ex.moos");
  BOOST_CHECK(f.problems().empty());
  BOOST_CHECK_EQUAL(f.global("ServerPort").value(), "9001");
  BOOST_CHECK_EQUAL(f.globalDouble("serverport").value(), 9001);
  BOOST_CHECK_EQUAL(f.global("AppTick").value(), "8");  // global lookup scans blocks too
  BOOST_CHECK(f.hasBlock("pLogger"));
  BOOST_CHECK_EQUAL(f.blockValue("pLogger", "APPTICK").value(), "8");
  BOOST_CHECK_EQUAL(f.blockValue("pLogger", "quoted").value(), "a // b");
  BOOST_CHECK_EQUAL(f.blockValue("pLogger", "spaced").value(), "hello big   world");
  BOOST_CHECK_EQUAL(f.blockValue("pLogger", "PATH").value(), "/tmp/logs");
  BOOST_CHECK(!f.blockValue("pLogger", "empty"));
  auto params = f.block("PLOGGER");
  BOOST_REQUIRE_EQUAL(params.size(), 6u);
  BOOST_CHECK_EQUAL(params.front().name, "AppTick");
  BOOST_CHECK_EQUAL(params.front().line, 5);
  BOOST_CHECK_EQUAL(params.back().value, "NAV_X @ 0 NOSYNC");
}

BOOST_AUTO_TEST_CASE(comments_and_environment) {
  setenv("MOOSIVP_TEST_HOME", "/home/x", 1);
  MissionFile f = MissionFile::fromString(
      "// whole line\nurl = http://x.org\nhome = ${MOOSIVP_TEST_HOME}/y\nmissing = "
      "${NOPE_NOT_SET}\n",
      "c.moos");
  BOOST_CHECK_EQUAL(f.global("url").value(), "http:");
  BOOST_CHECK_EQUAL(f.global("home").value(), "/home/x/y");
  BOOST_CHECK_EQUAL(f.global("missing").value(), "NOPE_NOT_SET");
  BOOST_REQUIRE_EQUAL(f.problems().size(), 1u);
  BOOST_CHECK_EQUAL(f.problems()[0],
                    "c.moos:4: no define: or environment value for ${NOPE_NOT_SET}");
}

BOOST_AUTO_TEST_CASE(syntax_errors_name_file_and_line) {
  MissionFile f = MissionFile::fromString(
      "ProcessConfig = pA\nx = 1\nProcessConfig = pB\n{\n  good = 1\n  what is this\n}\n"
      "ProcessConfig = pC\n{\n  a = 1\n",
      "bad.moos");
  BOOST_CHECK(!f.hasBlock("pA"));
  BOOST_CHECK(f.hasBlock("pB"));
  BOOST_CHECK(!f.hasBlock("pC"));  // unterminated blocks are absent, as in the original
  BOOST_REQUIRE_EQUAL(f.problems().size(), 3u);
  BOOST_CHECK_EQUAL(f.problems()[0],
                    "bad.moos:2: expected '{' to open the ProcessConfig block of pA (line 1)");
  BOOST_CHECK_EQUAL(
      f.problems()[1],
      "bad.moos:6: expected 'parameter = value' in the block of pB, got 'what is this'");
  BOOST_CHECK_EQUAL(
      f.problems()[2],
      "bad.moos:8: the block of pC is not closed with '}' before the end of the file");
}

BOOST_AUTO_TEST_CASE(first_block_wins_and_values_keep_equals) {
  MissionFile f = MissionFile::fromString(
      "ProcessConfig = pShare\n{\n input = route = localhost:9201\n}\n"
      "ProcessConfig = pShare\n{\n input = other\n}\n",
      "s.moos");
  BOOST_CHECK_EQUAL(f.blockValue("pShare", "input").value(), "route = localhost:9201");
  BOOST_CHECK_EQUAL(f.blockNames().size(), 2u);
}

BOOST_AUTO_TEST_CASE(missing_file_is_an_error_not_a_crash) {
  std::string error;
  BOOST_CHECK(!MissionFile::load("/nonexistent/x.moos", error));
  BOOST_CHECK_EQUAL(error, "cannot open mission file /nonexistent/x.moos");
}

// The project's own missions (missions/) read cleanly: every one has the blocks pAntler
// and the helm need and the global community. (The original's files: the fixture tests.)
BOOST_AUTO_TEST_CASE(our_missions_read) {
  const char* source = std::getenv("MOOSIVP_SOURCE");
  BOOST_REQUIRE(source);
  for (const char* path : {"s1_alpha/alpha.moos", "s2_bravo/bravo.moos", "s3_charlie/charlie.moos",
                           "s4_delta/delta.moos"}) {
    std::string error;
    auto f = MissionFile::load(std::string(source) + "/missions/" + path, error);
    BOOST_REQUIRE_MESSAGE(f, error);
    BOOST_CHECK_MESSAGE(f->hasBlock("ANTLER"), path);
    BOOST_CHECK_MESSAGE(f->hasBlock("pHelmIvP"), path);
    BOOST_CHECK_MESSAGE(f->global("Community").has_value(), path);
  }
}

BOOST_AUTO_TEST_CASE(a_define_that_refers_to_itself_is_reported_not_looped_on) {
  MissionFile f = MissionFile::fromString("define: A = x${A}\nv = ${A}\n", "d.moos");
  BOOST_REQUIRE_EQUAL(f.problems().size(), 2u);
  BOOST_CHECK_EQUAL(f.problems()[1],
                    "d.moos:2: ${} expansion does not end (a define: that refers to itself?)");
  BOOST_CHECK(f.global("v").has_value());
}
