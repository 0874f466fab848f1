#include <boost/test/unit_test.hpp>

#include "ScopeReport.h"
#include "TerminalColor.h"
#include "scope_test_mail.h"

namespace {
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
Scope alphaScope() {
  ScopeSettings s;
  s.addVars("NAV_X, NAV_Y, DEPLOY, RETURN, IVPHELM_STATE");
  Scope scope(s);
  scope.onMail(mailDouble("DB_UPTIME", 1000, "MOOSDB_alpha", 2000), 0);  // DB started at 1000
  scope.onMail(mailString("DEPLOY", "false", "pHelmIvP", 1007.77), 0);
  scope.onMail(mailDouble("NAV_X", 0, "uSimMarine", 2212.41), 0);
  scope.onMail(mailDouble("NAV_Y", -10, "uSimMarine", 2212.41), 0);
  scope.onMail(mailString("IVPHELM_STATE", "PARK", "pHelmIvP", 2212.42), 0);
  return scope;
}
}  // namespace

BOOST_AUTO_TEST_CASE(scoping_report_with_all_columns) {
  Scope scope = alphaScope();
  ScopeSettings& s = scope.settings();
  s.display_source = s.display_time = s.display_community = true;
  BOOST_CHECK_EQUAL(scopeReport(scope, 0),
                    "VarName        (S)ource    (T)ime   (C)ommunity  VarValue (SCOPING:EVENTS)\n"
                    "-------------  ----------  -------  -----------  -------------------------\n"
                    "DEPLOY         pHelmIvP    7.77     alpha        \"false\"\n"
                    "IVPHELM_STATE  pHelmIvP    1212.42  alpha        \"PARK\"\n"
                    "NAV_X          uSimMarine  1212.41  alpha        0\n"
                    "NAV_Y          uSimMarine  1212.41  alpha        -10\n"
                    "RETURN                                           n/a\n");
}

BOOST_AUTO_TEST_CASE(columns_off_keep_short_headers) {
  Scope scope = alphaScope();
  scope.settings().refresh_mode = RefreshMode::Paused;
  const std::string r = scopeReport(scope, 0);
  BOOST_CHECK(has(r, "VarName        (S)  (T)  (C)  VarValue (SCOPING:PAUSED)\n"));
  BOOST_CHECK(has(r, "NAV_Y                         -10\n"));
}

BOOST_AUTO_TEST_CASE(aux_source_in_brackets_else_source) {
  ScopeSettings s;
  s.addVars("A, B");
  s.display_aux_source = true;
  Scope scope(s);
  CMOOSMsg a = mailString("A", "x", "pHelmIvP");
  a.SetSourceAux("241:waypoint_return");
  scope.onMail(a, 0);
  scope.onMail(mailString("B", "y", "pOther"), 0);
  const std::string r = scopeReport(scope, 0);
  BOOST_CHECK(has(r, "(S)ource"));
  BOOST_CHECK(has(r, "A        [241:waypoint_return]"));
  BOOST_CHECK(has(r, "B        pOther"));
}

BOOST_AUTO_TEST_CASE(truncation_wrapping_and_color) {
  ScopeSettings s;
  s.addVars("LONG");
  s.colors.add("LONG, magenta");
  Scope scope(s);
  scope.onMail(mailString("LONG", std::string(30, 'x') + std::string(30, 'y')), 0);
  scope.settings().trunc = true;
  scope.settings().trunc_len = 10;
  BOOST_CHECK(has(scopeReport(scope, 0), *colorCode("magenta") + "LONG" + std::string(20, ' ') +
                                             "\"xxxxxxxxxx...\"" + kColorReset));
  scope.settings().trunc = false;
  scope.settings().wrap = true;
  scope.settings().wrap_len = 25;
  const std::string r = scopeReport(scope, 0);
  BOOST_CHECK(has(r, "\"" + std::string(24, 'x') + kColorReset + "\n"));
  BOOST_CHECK(has(r, std::string(6, 'x') + std::string(19, 'y') + kColorReset + "\n"));
  BOOST_CHECK(has(r, std::string(11, 'y') + "\"" + kColorReset + "\n"));
}

BOOST_AUTO_TEST_CASE(history_report_counts_and_limits) {
  ScopeSettings s;
  s.history_var = "DESIRED_HEADING";
  s.content_mode = ContentMode::History;
  s.display_source = s.display_time = true;
  s.history_lines = 5;
  Scope scope(s);
  scope.onMail(mailDouble("DB_UPTIME", 0, "MOOSDB", 0), 0);
  scope.onMail(mailDouble("DESIRED_HEADING", 113, "pHelmIvP", 21.67), 0);
  for (int i = 0; i < 13; ++i)
    scope.onMail(mailDouble("DESIRED_HEADING", 114, "pHelmIvP", 24.94), 0);
  for (int v = 150; v < 160; ++v)
    scope.onMail(mailDouble("DESIRED_HEADING", v, "pHelmIvP", 30 + v), 0);
  std::string r = scopeReport(scope, 0);
  BOOST_CHECK(has(r, "VarName          (S)ource  (T)ime  (C)  VarValue (HISTORY:EVENTS)\n"));
  BOOST_CHECK(has(r, "DESIRED_HEADING  pHelmIvP  189.00       (1) 159\n"));
  BOOST_CHECK(!has(r, "(13) 114"));  // only the last 5 lines
  scope.settings().history_lines = 40;
  scope.settings().display_history_var = false;
  r = scopeReport(scope, 0);
  BOOST_CHECK(has(r, "pHelmIvP  24.94        (13) 114\n"));
  BOOST_CHECK(r.rfind("(S)ource", 0) == 0);  // no VarName column
}

BOOST_AUTO_TEST_CASE(history_without_a_variable_says_how_to_set_one) {
  ScopeSettings s;
  s.content_mode = ContentMode::History;
  BOOST_CHECK(has(scopeReport(Scope(s), 0), "--history="));
}

BOOST_AUTO_TEST_CASE(processes_report) {
  ScopeSettings s;
  s.content_mode = ContentMode::Procs;
  Scope scope(s);
  scope.onMail(mailString("DB_CLIENTS", "pHelmIvP,pLogger,", "MOOSDB_alpha"), 10);
  scope.onMail(mailDouble("X", 1, "pHelmIvP"), 12);
  scope.includeProcess("pLogger");
  std::string r = scopeReport(scope, 13.5);
  BOOST_CHECK(has(r, "PROC_WATCH_SUMMARY: (uProcessWatch is not running)\n"));
  BOOST_CHECK(has(r, "ID  Process Name  Mail  Client\n"));
  BOOST_CHECK(has(r, "1   pHelmIvP      1.50  3.50\n"));
  BOOST_CHECK(has(r, "+a  pLogger       -     3.50\n"));
  scope.onMail(mailString("PROC_WATCH_SUMMARY", "All Present"), 14);
  BOOST_CHECK(has(scopeReport(scope, 14), "PROC_WATCH_SUMMARY: All Present\n"));
}

BOOST_AUTO_TEST_CASE(help_report_lists_the_keys) {
  ScopeSettings s;
  s.content_mode = ContentMode::Help;
  const std::string r = scopeReport(Scope(s), 0);
  BOOST_CHECK(has(r, "KeyStroke  Function"));
  BOOST_CHECK(has(r, "(HELP)"));
  BOOST_CHECK(has(r, "u/SPC      Refresh Mode: Update then Pause"));
  BOOST_CHECK(has(r, "A          Display all variables in the database"));
}
