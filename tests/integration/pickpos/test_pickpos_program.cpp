// pickpos as init_field.sh runs it: one line per vehicle on stdout, exit 0; a bad command
// line says why on stderr and exits 1.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>

#include "TestProcess.h"

using moos::test::TestProcess;

BOOST_AUTO_TEST_CASE(the_three_calls_of_init_field_sh) {
  struct Case {
    std::vector<std::string> args;
    std::string out;
  };
  for (const Case& c :
       {Case{{"--amt=2", "--spd=2:2"}, "2\n2\n"}, Case{{"--amt=2", "--vnames"}, "abe\nben\n"},
        Case{{"--amt=2", "--colors"}, "yellow\nred\n"}}) {
    TestProcess p("pickpos", c.args);
    auto status = p.waitExit(10);
    BOOST_REQUIRE(status);
    BOOST_TEST(WIFEXITED(*status));
    BOOST_TEST(WEXITSTATUS(*status) == 0);
    BOOST_TEST(p.output() == c.out);
  }
}

BOOST_AUTO_TEST_CASE(a_seed_repeats_random_positions) {
  auto once = [] {
    TestProcess p("pickpos", {"--amt=3", "--poly=0,0:100,0:100,100:0,100", "--seed=42"});
    p.waitExit(10);
    return p.output();
  };
  const std::string first = once();
  BOOST_TEST(first.find("x=") == 0u);
  BOOST_TEST(once() == first);
}

BOOST_AUTO_TEST_CASE(a_bad_command_line_exits_1_and_says_why) {
  TestProcess p("pickpos", {"--amt=2"});
  auto status = p.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_TEST(WEXITSTATUS(*status) == 1);
  BOOST_TEST(p.output().empty());
  BOOST_TEST(p.errorOutput().find("pickpos: nothing to pick") == 0u);
  TestProcess h("pickpos", {"--help"});
  h.waitExit(10);
  BOOST_TEST(h.output().find("Usage: pickpos --amt=N") == 0u);
}
