#include <boost/test/unit_test.hpp>

#include "RunLine.h"

BOOST_AUTO_TEST_CASE(plain_and_aliased_run_lines) {
  RunLineParse p = parseRunLine("MOOSDB @ NewConsole = false", 7);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK(p.problems.empty());
  BOOST_CHECK_EQUAL(p.run->program, "MOOSDB");
  BOOST_CHECK_EQUAL(p.run->moos_name, "MOOSDB");
  BOOST_CHECK(!p.run->new_console);
  BOOST_CHECK_EQUAL(p.run->line, 7);

  p = parseRunLine("pShare @ NewConsole = false ~ pShare_2", 1);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK_EQUAL(p.run->program, "pShare");
  BOOST_CHECK_EQUAL(p.run->moos_name, "pShare_2");

  p = parseRunLine("/opt/moos/bin/pFoo @ InhibitMOOSParams=TRUE", 1);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK_EQUAL(p.run->program, "/opt/moos/bin/pFoo");
  BOOST_CHECK_EQUAL(p.run->moos_name, "pFoo");
  BOOST_CHECK(p.run->inhibit_moos_params);
}

BOOST_AUTO_TEST_CASE(options) {
  RunLineParse p = parseRunLine(
      "pHelmIvP @ newconsole = 1, extraprocessparams=HParams, path=/x/bin, XConfig=X1, "
      "antlerid=drone1, Win32Config=W, bogus=3 ~ helm, ignored",
      3);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK(p.problems.empty());
  BOOST_CHECK(p.run->new_console);
  BOOST_CHECK_EQUAL(p.run->extra_params, "HParams");
  BOOST_CHECK_EQUAL(p.run->path, "/x/bin");
  BOOST_CHECK_EQUAL(p.run->xconfig, "X1");
  BOOST_CHECK_EQUAL(p.run->antler_id, "drone1");
  BOOST_CHECK_EQUAL(p.run->moos_name, "helm");  // up to the first comma after '~'

  p = parseRunLine("pA @ xconfig=X1", 1);  // XConfig is case-sensitive
  BOOST_REQUIRE(p.run);
  BOOST_CHECK(p.run->xconfig.empty());

  p = parseRunLine("pA @ NewConsole = maybe", 1);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK(!p.run->new_console);
  BOOST_REQUIRE_EQUAL(p.problems.size(), 1u);
  BOOST_CHECK_EQUAL(p.problems[0], "NewConsole expects true or false, not \"maybe\"");
}

BOOST_AUTO_TEST_CASE(white_space_is_removed_everywhere) {
  RunLineParse p = parseRunLine(" p Logger\t@ New Console = true ~ my log ", 1);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK_EQUAL(p.run->program, "pLogger");
  BOOST_CHECK(p.run->new_console);
  BOOST_CHECK_EQUAL(p.run->moos_name, "mylog");
}

BOOST_AUTO_TEST_CASE(bad_lines) {
  RunLineParse p = parseRunLine("@ NewConsole = false", 4);
  BOOST_CHECK(!p.run);
  BOOST_REQUIRE_EQUAL(p.problems.size(), 1u);
  BOOST_CHECK_EQUAL(p.problems[0], "no process specified - RUN=???");

  p = parseRunLine("/opt/bin/ @ NewConsole = false", 4);
  BOOST_CHECK(!p.run);
  BOOST_REQUIRE_EQUAL(p.problems.size(), 1u);
  BOOST_CHECK_EQUAL(p.problems[0],
                    "Error in configuration  -MOOS Name cannot end in \" / \" : /opt/bin/");

  // Without '@' the whole right-hand side is the program, as in the original; we warn.
  p = parseRunLine("pX ~ alias", 4);
  BOOST_REQUIRE(p.run);
  BOOST_CHECK_EQUAL(p.run->program, "pX~alias");
  BOOST_CHECK_EQUAL(p.problems.size(), 1u);
}
