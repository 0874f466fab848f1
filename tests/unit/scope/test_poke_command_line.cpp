#include <boost/test/unit_test.hpp>
#include <sstream>

#include "PokeCommandLine.h"

BOOST_AUTO_TEST_CASE(mission_file_and_pairs) {
  auto cl = PokeCommandLine::parse({"alpha.moos", "DEPLOY=true,", "MOOS_MANUAL_OVERRIDE=false"});
  BOOST_CHECK_EQUAL(cl.mission_file, "alpha.moos");
  BOOST_REQUIRE_EQUAL(cl.pokes.size(), 2u);
  BOOST_CHECK_EQUAL(cl.pokes[1].var(), "MOOS_MANUAL_OVERRIDE");
  BOOST_CHECK(!cl.needsPrompt());
  BOOST_CHECK(cl.problems.empty());
  BOOST_CHECK(cl.frameworkArgs() == std::vector<std::string>{"alpha.moos"});
}

BOOST_AUTO_TEST_CASE(host_and_port_options) {
  auto cl = PokeCommandLine::parse({"FOO=bar", "--host=18.38.2.158", "--port=9000"});
  BOOST_CHECK(!cl.needsPrompt());
  BOOST_CHECK_EQUAL(*cl.server.host, "18.38.2.158");
  BOOST_CHECK_EQUAL(*cl.server.port, 9000);
  BOOST_CHECK(cl.frameworkArgs() ==
              (std::vector<std::string>{"--moos_host=18.38.2.158", "--moos_port=9000"}));
  cl = PokeCommandLine::parse({"FOO=bar", "--serverhost=h", "--server_port=9100"});
  BOOST_CHECK_EQUAL(*cl.server.host, "h");
  BOOST_CHECK_EQUAL(*cl.server.port, 9100);
}

BOOST_AUTO_TEST_CASE(no_server_information_prompts) {
  BOOST_CHECK(PokeCommandLine::parse({"FOO=bar"}).needsPrompt());
  BOOST_CHECK(PokeCommandLine::parse({"FOO=bar", "--port=9000"}).needsPrompt());
}

BOOST_AUTO_TEST_CASE(bad_port_is_a_problem) {
  BOOST_CHECK_EQUAL(PokeCommandLine::parse({"FOO=bar", "--port=abc"}).problems.size(), 1u);
  BOOST_CHECK_EQUAL(PokeCommandLine::parse({"FOO=bar", "--port=70000"}).problems.size(), 1u);
  BOOST_CHECK_EQUAL(PokeCommandLine::parse({"=bar"}).problems.size(), 1u);
}

BOOST_AUTO_TEST_CASE(other_options_go_to_the_framework) {
  auto cl = PokeCommandLine::parse({"--help"});
  BOOST_CHECK(cl.pokes.empty());
  BOOST_CHECK(cl.frameworkArgs() == std::vector<std::string>{"--help"});
}

BOOST_AUTO_TEST_CASE(prompt_takes_defaults_on_return) {
  ServerAddress a;
  std::istringstream in("\n\n");
  std::ostringstream out;
  promptForServer(a, in, out);
  BOOST_CHECK_EQUAL(*a.host, "localhost");
  BOOST_CHECK_EQUAL(*a.port, 9000);
  BOOST_CHECK_EQUAL(out.str(),
                    "Enter Server: [localhost]   The server is set to \"localhost\"\n"
                    "Enter Port: [9000]   The port is set to \"9000\"\n");
}

BOOST_AUTO_TEST_CASE(prompt_takes_typed_values_and_asks_again_on_a_bad_port) {
  ServerAddress a;
  std::istringstream in("10.0.0.2\nxyz\n9123\n");
  std::ostringstream out;
  promptForServer(a, in, out);
  BOOST_CHECK_EQUAL(*a.host, "10.0.0.2");
  BOOST_CHECK_EQUAL(*a.port, 9123);
  BOOST_CHECK(out.str().find("The port is set to \"9123\"") != std::string::npos);
  BOOST_CHECK(out.str().find("\"xyz\" is not a port number") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(prompt_asks_only_for_what_is_missing_and_survives_end_of_input) {
  ServerAddress a;
  a.host = "h";
  std::istringstream in("");
  std::ostringstream out;
  promptForServer(a, in, out);
  BOOST_CHECK_EQUAL(*a.host, "h");
  BOOST_CHECK_EQUAL(*a.port, 9000);
  BOOST_CHECK(out.str().find("Enter Server") == std::string::npos);
}
