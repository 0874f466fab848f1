#include <boost/test/unit_test.hpp>

#include "ParamTable.h"

namespace {

struct Settings {
  bool verbose = false;
  int count = 3;
  double speed = 1.5;
  double ratio = 0.5;
  std::string label = "none";
  std::vector<std::string> vars;
  std::string mode = "fast";
};

ParamTable makeTable(Settings& s) {
  ParamTable t;
  t.add("verbose", s.verbose, "print more")
      .add("count", s.count, "how many")
      .add("speed", s.speed, "metres per second")
      .add("ratio", s.ratio, 0, 1, "a fraction")
      .add("label", s.label, "a name")
      .add("var", s.vars, "variables to watch")
      .add("mode", "fast|slow", "fast", "how to run", [&s](const std::string& v, std::string& why) {
        if (v != "fast" && v != "slow") {
          why = "expected fast or slow";
          return false;
        }
        s.mode = v;
        return true;
      });
  return t;
}

const char* kMission = R"(ProcessConfig = uTest
{
  VERBOSE = true
  count   = 7
  speed   = abc
  ratio   = 2
  label   = hello big world
  var     = A, B
  var     = C
  bogus   = 1
  mode    = slow
  count   = 9
}
)";

}  // namespace

BOOST_AUTO_TEST_CASE(applies_values_and_reports_file_and_line) {
  Settings s;
  ParamTable t = makeTable(s);
  MissionFile f = MissionFile::fromString(kMission, "m.moos");
  std::vector<std::string> w = t.apply(f.block("uTest"), f);
  BOOST_CHECK(s.verbose);
  BOOST_CHECK_EQUAL(s.count, 7);  // the second count is refused
  BOOST_CHECK_EQUAL(s.speed, 1.5);
  BOOST_CHECK_EQUAL(s.ratio, 0.5);
  BOOST_CHECK_EQUAL(s.label, "hello big world");
  BOOST_CHECK((s.vars == std::vector<std::string>{"A", "B", "C"}));
  BOOST_CHECK_EQUAL(s.mode, "slow");
  BOOST_REQUIRE_EQUAL(w.size(), 4u);
  BOOST_CHECK_EQUAL(w[0], "m.moos:5: bad value for 'speed': 'abc' (expected a number)");
  BOOST_CHECK_EQUAL(w[1], "m.moos:6: bad value for 'ratio': '2' (expected a number in [0,1])");
  BOOST_CHECK_EQUAL(w[2], "m.moos:10: unknown parameter 'bogus'");
  BOOST_CHECK_EQUAL(w[3], "m.moos:12: 'count' already set on line 4; this line is ignored");
}

BOOST_AUTO_TEST_CASE(also_known_names_are_not_unknown) {
  Settings s;
  ParamTable t = makeTable(s);
  bool flag = false;
  ParamTable base;
  base.add("bogus", flag, "framework parameter");
  MissionFile f = MissionFile::fromString(kMission, "m.moos");
  std::vector<std::string> w = t.apply(f.block("uTest"), f, &base);
  for (const std::string& x : w) BOOST_CHECK(x.find("bogus") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(example_and_help_come_from_the_declarations) {
  Settings s;
  ParamTable t = makeTable(s);
  std::string ex = t.exampleLines();
  BOOST_CHECK(ex.find("  verbose = false") != std::string::npos);
  BOOST_CHECK(ex.find("speed = 1.5") != std::string::npos);
  BOOST_CHECK(ex.find("// metres per second") != std::string::npos);
  BOOST_CHECK(ex.find("mode = fast") != std::string::npos);
  std::string help = t.helpText();
  BOOST_CHECK(help.find("ratio  (double [0,1], default 0.5)") != std::string::npos);
  BOOST_CHECK(help.find("var  (string list, repeatable)") != std::string::npos);
  BOOST_CHECK(help.find("how many") != std::string::npos);
  BOOST_CHECK(t.find("VERBOSE") != nullptr);
  BOOST_CHECK(t.find("nothing") == nullptr);
}

BOOST_AUTO_TEST_CASE(redeclaring_replaces) {
  ParamTable t;
  double a = 1, b = 2;
  t.add("AppTick", a, "first");
  t.add("apptick", b, "second");
  BOOST_REQUIRE_EQUAL(t.specs().size(), 1u);
  BOOST_CHECK_EQUAL(t.specs()[0].doc, "second");
}
