#include <boost/test/unit_test.hpp>

#include "TerminalColor.h"
#include "XMSCommandLine.h"

namespace {
XMSCommandLine parse(const std::vector<std::string>& args) {
  return XMSCommandLine::parse(args, [](const std::string& n) { return n == "SCOPE_GPS"; });
}
ScopeSettings applied(const std::vector<std::string>& args, ScopeSettings s = {}) {
  XMSCommandLine cl = parse(args);
  BOOST_CHECK_MESSAGE(cl.problems.empty(),
                      "problem: " << (cl.problems.empty() ? std::string() : cl.problems.front()));
  cl.apply(s);
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(variables_are_added_to_the_file_list_unless_clean) {
  ScopeSettings file;
  file.addVars("FROM_FILE");
  file.addSources("pFile");
  ScopeSettings s = applied({"alpha.moos", "NAV_X", "NAV_Y"}, file);
  BOOST_CHECK(s.vars == (std::vector<std::string>{"FROM_FILE", "NAV_X", "NAV_Y"}));
  s = applied({"alpha.moos", "NAV_X", "--clean"}, file);
  BOOST_CHECK(s.vars == std::vector<std::string>{"NAV_X"});
  BOOST_CHECK(s.sources.empty());
}

BOOST_AUTO_TEST_CASE(documented_options) {
  ScopeSettings s = applied({"--all", "-g", "--mode=streaming", "--show=source,time,community,aux",
                             "--src=pHelmIvP,pMarineViewer", "--trunc=30", "--termint=2",
                             "--history=DESIRED_HEADING", "--colormap=NAV_X,blue", "--colorany=A,B",
                             "--filter=NAV", "--mask=virgin,empty"});
  BOOST_CHECK(s.display_all);
  BOOST_CHECK(!s.display_virgins);
  BOOST_CHECK(!s.display_empty_strings);
  BOOST_CHECK(s.refresh_mode == RefreshMode::Streaming);
  BOOST_CHECK(s.display_source && s.display_time && s.display_community && s.display_aux_source);
  BOOST_CHECK(s.sources == (std::vector<std::string>{"pHelmIvP", "pMarineViewer"}));
  BOOST_CHECK(s.trunc);
  BOOST_CHECK_EQUAL(s.trunc_len, 30u);
  BOOST_CHECK_EQUAL(s.term_report_interval, 2.0);
  BOOST_CHECK_EQUAL(s.history_var, "DESIRED_HEADING");
  BOOST_CHECK_EQUAL(s.colors.codeFor("NAV_X", "", ""), *colorCode("blue"));
  BOOST_CHECK_EQUAL(s.colors.codeFor("A", "", ""), *colorCode("red"));
  BOOST_CHECK_EQUAL(s.filter, "NAV");
}

BOOST_AUTO_TEST_CASE(shortcuts) {
  ScopeSettings s = applied({"-t", "-p", "-a"});
  BOOST_CHECK(s.trunc);
  BOOST_CHECK_EQUAL(s.trunc_len, 25u);
  BOOST_CHECK(s.refresh_mode == RefreshMode::Paused);
  BOOST_CHECK(s.display_all);
  s = applied({"-s"});
  BOOST_CHECK(s.display_source && !s.display_time);
  s = applied({"-st"});
  BOOST_CHECK(s.display_source && s.display_time);
}

BOOST_AUTO_TEST_CASE(command_line_beats_the_file) {
  ScopeSettings file;
  file.history_var = "FILE_VAR";
  file.refresh_mode = RefreshMode::Paused;
  ScopeSettings s = applied({"--history=CL_VAR", "--mode=events"}, file);
  BOOST_CHECK_EQUAL(s.history_var, "CL_VAR");
  BOOST_CHECK(s.refresh_mode == RefreshMode::Events);
}

BOOST_AUTO_TEST_CASE(server_aliases_and_framework_arguments) {
  for (auto [h, p] : {std::pair{"--serverhost=10.25.0.191", "--serverport=9001"},
                      std::pair{"--mooshost=10.25.0.191", "--moosport=9001"},
                      std::pair{"--server_host=10.25.0.191", "--server_port=9001"}}) {
    XMSCommandLine cl = parse({h, p, "--moos_time_warp=2", "-h"});
    BOOST_CHECK(!cl.needsPrompt());
    BOOST_CHECK(cl.infoOnly());
    BOOST_CHECK(cl.frameworkArgs("uXMS_5") ==
                (std::vector<std::string>{"--moos_time_warp=2", "-h", "--moos_host=10.25.0.191",
                                          "--moos_port=9001", "--moos_name=uXMS_5"}));
  }
  BOOST_CHECK(parse({"NAV_X"}).needsPrompt());
  BOOST_CHECK(!parse({"alpha.moos"}).needsPrompt());
}

BOOST_AUTO_TEST_CASE(second_argument_alias_as_pantler_passes_it) {
  XMSCommandLine cl = parse({"alpha.moos", "uXMS_GPS"});
  BOOST_CHECK_EQUAL(cl.alias, "uXMS_GPS");
  cl = parse({"alpha.moos", "SCOPE_GPS", "NAV_X"});
  BOOST_CHECK_EQUAL(cl.alias, "SCOPE_GPS");
  BOOST_CHECK(cl.frameworkArgs("") ==
              (std::vector<std::string>{"alpha.moos", "--alias=SCOPE_GPS"}));
  cl = parse({"alpha.moos", "NAV_X"});  // a variable, not an alias
  BOOST_CHECK(cl.alias.empty());
  BOOST_CHECK_EQUAL(parse({"--alias=X"}).alias, "X");
}

BOOST_AUTO_TEST_CASE(bad_values_are_problems) {
  for (const char* bad :
       {"--mode=fast", "--trunc=5", "--trunc=x", "--termint=11", "--show=size",
        "--colormap=NAV_X,yellow", "--mask=all", "--bogus", "--reports=0", "--serverport=abc"})
    BOOST_CHECK_MESSAGE(!parse({bad}).problems.empty(), bad);
  BOOST_CHECK_EQUAL(*parse({"--reports=3"}).reports, 3u);
}

BOOST_AUTO_TEST_CASE(trunc_data_as_boolean_or_length) {
  ScopeSettings s;
  BOOST_CHECK(s.setTruncation("true"));
  BOOST_CHECK(s.trunc);
  BOOST_CHECK_EQUAL(s.trunc_len, ScopeSettings::kDefaultTruncLen);
  BOOST_CHECK(s.setTruncation("false"));
  BOOST_CHECK(!s.trunc);
  BOOST_CHECK(s.setTruncation("100"));
  BOOST_CHECK_EQUAL(s.trunc_len, 100u);
  BOOST_CHECK(s.setTruncation("0"));
  BOOST_CHECK(!s.trunc);
  BOOST_CHECK(!s.setTruncation("9"));
  BOOST_CHECK(!s.setTruncation("1001"));
}
