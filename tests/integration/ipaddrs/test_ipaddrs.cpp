// ipaddrs.sh as launch_shoreside.sh runs it: `ipaddrs.sh --blunt` prints one IPv4 address
// and exits 0, or prints nothing and exits 1 where the machine has only loopback (a fresh
// network namespace, when this user may make one).
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <regex>

#include "TestProcess.h"

using moos::test::TestProcess;

namespace {
int exitCode(TestProcess& p) {
  auto status = p.waitExit(10);
  BOOST_REQUIRE(status);
  return WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}
}  // namespace

BOOST_AUTO_TEST_CASE(blunt_prints_one_address_or_fails) {
  TestProcess p("ipaddrs.sh", {"--blunt"});
  const int code = exitCode(p);
  if (code == 0) {
    BOOST_TEST(std::regex_match(p.output(), std::regex(R"(\d+\.\d+\.\d+\.\d+\n)")), p.output());
    BOOST_TEST(p.output().rfind("127.", 0) != 0u);
  } else {
    BOOST_TEST(code == 1);
    BOOST_TEST(p.output().empty());
  }
}

BOOST_AUTO_TEST_CASE(only_loopback_means_exit_1_so_scripts_keep_localhost) {
  TestProcess probe("/usr/bin/unshare", {"-rn", "true"});
  if (exitCode(probe) != 0) {
    BOOST_TEST_MESSAGE("cannot make a network namespace here; case not run");
    return;
  }
  TestProcess p("/usr/bin/unshare", {"-rn", moos::test::binaryPath("ipaddrs.sh"), "--blunt"});
  BOOST_TEST(exitCode(p) == 1);
  BOOST_TEST(p.output().empty());
}

BOOST_AUTO_TEST_CASE(a_bad_argument_is_refused) {
  TestProcess p("ipaddrs.sh", {"--frobnicate"});
  BOOST_TEST(exitCode(p) == 2);
  BOOST_TEST(p.errorOutput().find("bad argument") != std::string::npos);
}
