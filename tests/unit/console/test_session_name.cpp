// A viewer session's MOOS name: a random suffix on the program's name unless the command line
// names the session already, so two viewers on one DB do not take the same name.
#include <boost/test/unit_test.hpp>

#include "SessionName.h"

namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_random_name_is_the_base_and_a_bounded_number) {
  for (int i = 0; i < 50; ++i) {
    const std::string n = randomSessionName("uMAC", 9);
    BOOST_REQUIRE(n.size() == 6u);
    BOOST_TEST(startsWith(n, "uMAC_"), n);
    BOOST_TEST((n[5] >= '0' && n[5] <= '9'), n);
  }
}

BOOST_AUTO_TEST_CASE(an_unnamed_session_gets_a_random_moos_name) {
  std::vector<std::string> args = {"uMAC", "alpha.moos"};
  nameSessionUnlessNamed(args, "uMAC", 9999);
  BOOST_REQUIRE(args.size() == 3u);
  BOOST_TEST(startsWith(args[2], "--moos_name=uMAC_"), args[2]);
}

BOOST_AUTO_TEST_CASE(a_named_session_keeps_its_name) {
  for (const std::vector<std::string>& given :
       {std::vector<std::string>{"uMAC", "alpha.moos", "uMAC_shore"},
        std::vector<std::string>{"uMAC", "alpha.moos", "--moos_name=watcher"},
        std::vector<std::string>{"uMAC", "alpha.moos", "--moos_app_name", "watcher"}}) {
    std::vector<std::string> args = given;
    nameSessionUnlessNamed(args, "uMAC", 9999);
    BOOST_TEST(args == given);
  }
}
