#include <boost/test/unit_test.hpp>

#include "MissionOverloads.h"

BOOST_AUTO_TEST_CASE(time_warp_line_is_commented_and_replaced) {
  std::string out =
      applyOverloads("ServerPort = 9000\nMOOSTimeWarp = 1   // warp\n", {{"MOOSTimeWarp", "10"}});
  BOOST_CHECK_EQUAL(out,
                    "ServerPort = 9000\n"
                    "//----  Next Line was commented and replaced with a command line overload "
                    "---- //\n"
                    "//MOOSTimeWarp = 1   // warp    (default)\n"
                    "MOOSTimeWarp = 10\n"
                    "\n");
}

BOOST_AUTO_TEST_CASE(every_scope_exact_names_only) {
  std::string in =
      "AppTick = 4\n"
      "// AppTick = 3\n"
      "apptick = 5\n"
      "ProcessConfig = pA\n{\n  App Tick\t= 8\n}\n"
      "AppTick\n";
  std::string out = applyOverloads(in, {{"AppTick", "1"}, {"AppTick", "2"}, {"Nowhere", "x"}});
  const std::string c =
      "//----  Next Line was commented and replaced with a command line overload ---- //\n";
  BOOST_CHECK_EQUAL(out, c +
                             "//AppTick = 4    (default)\nAppTick = 2\n"
                             "// AppTick = 3\n"
                             "apptick = 5\n"
                             "ProcessConfig = pA\n{\n" +
                             c + "//  App Tick\t= 8    (default)\nAppTick = 2\n}\nAppTick\n\n");
}

BOOST_AUTO_TEST_CASE(no_overloads_copies_with_an_extra_empty_line) {
  BOOST_CHECK_EQUAL(applyOverloads("a = 1\nb = 2", {}), "a = 1\nb = 2\n\n");
  BOOST_CHECK_EQUAL(overloadedMissionPath("/x/alpha.moos"), "/x/alpha.moos++");
}
