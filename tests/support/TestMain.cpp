// The one main() of every Boost.Test executable (cmake/ProjectTesting.cmake links it in), so
// test files include <boost/test/unit_test.hpp> without defining BOOST_TEST_MODULE, and that
// header can be precompiled once for all of them (TestPch.h). The master suite is named
// after the program, as BOOST_TEST_MODULE used to name it.
#include <boost/test/unit_test.hpp>
#include <string>

namespace {
std::string g_program = "tests";

bool initTests() {
  boost::unit_test::framework::master_test_suite().p_name.value = g_program;
  return true;
}
}  // namespace

int main(int argc, char* argv[]) {
  if (argc > 0) {
    g_program = argv[0];
    g_program = g_program.substr(g_program.find_last_of('/') + 1);
  }
  return boost::unit_test::unit_test_main(&initTests, argc, argv);
}
