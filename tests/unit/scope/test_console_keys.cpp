#include <boost/test/unit_test.hpp>

#include "ConsoleKeys.h"
#include "ScopeReport.h"
#include "scope_test_mail.h"

namespace {
void type(ConsoleKeys& keys, const std::string& text) {
  for (char c : text) keys.onKey(c);
}
}  // namespace

BOOST_AUTO_TEST_CASE(column_toggles) {
  Scope scope;
  ConsoleKeys keys(scope);
  const ScopeSettings& s = scope.settings();
  type(keys, "stcxvjw");
  BOOST_CHECK(s.display_source && s.display_time && s.display_community && s.display_aux_source);
  BOOST_CHECK(!s.display_virgins && !s.display_history_var && s.wrap);
  type(keys, "s");
  BOOST_CHECK(!s.display_source);
  BOOST_CHECK(!keys.onKey('#'));  // unknown keys change nothing
}

BOOST_AUTO_TEST_CASE(refresh_modes) {
  Scope scope;
  ConsoleKeys keys(scope);
  type(keys, "r");
  BOOST_CHECK(scope.settings().refresh_mode == RefreshMode::Streaming);
  type(keys, " ");
  BOOST_CHECK(scope.settings().refresh_mode == RefreshMode::Paused);
  type(keys, "e");
  BOOST_CHECK(scope.settings().refresh_mode == RefreshMode::Events);
  BOOST_CHECK(keys.onKey('u'));  // asks for a report
  BOOST_CHECK(scope.settings().refresh_mode == RefreshMode::Paused);
}

BOOST_AUTO_TEST_CASE(content_modes_and_help_resume) {
  Scope scope;
  ConsoleKeys keys(scope);
  const ContentMode& mode = scope.settings().content_mode;
  type(keys, "z");
  BOOST_CHECK(mode == ContentMode::History);
  type(keys, "h");
  BOOST_CHECK(mode == ContentMode::Help);
  type(keys, "R");
  BOOST_CHECK(mode == ContentMode::History);
  type(keys, "p");
  BOOST_CHECK(mode == ContentMode::Procs);
  type(keys, "p");
  BOOST_CHECK(mode == ContentMode::History);
  type(keys, "d");
  BOOST_CHECK(mode == ContentMode::Scoping);
}

BOOST_AUTO_TEST_CASE(history_lines_and_truncation_limits) {
  Scope scope;
  ConsoleKeys keys(scope);
  const ScopeSettings& s = scope.settings();
  type(keys, std::string(30, '>'));
  BOOST_CHECK_EQUAL(s.history_lines, ScopeSettings::kMaxHistory);
  type(keys, std::string(30, '<'));
  BOOST_CHECK_EQUAL(s.history_lines, ScopeSettings::kMinHistory);
  type(keys, "'");
  BOOST_CHECK(s.trunc);
  BOOST_CHECK_EQUAL(s.trunc_len, 40u);
  type(keys, "`");
  BOOST_CHECK(!s.trunc);
  type(keys, "}");
  BOOST_CHECK(s.trunc);
  BOOST_CHECK_EQUAL(s.trunc_len, 45u);
  type(keys, std::string(20, '{'));
  BOOST_CHECK_EQUAL(s.trunc_len, ScopeSettings::kMinTruncLen);
}

BOOST_AUTO_TEST_CASE(filter_entry) {
  Scope scope;
  ConsoleKeys keys(scope);
  type(keys, "/NAX");
  BOOST_CHECK_EQUAL(keys.promptLine(), "Filter > [NAX]");
  keys.onKey(127);  // backspace
  type(keys, "V\n");
  BOOST_CHECK_EQUAL(scope.settings().filter, "NAV");
  BOOST_CHECK_EQUAL(keys.promptLine(), "");
  type(keys, "s");  // keys are commands again
  BOOST_CHECK(scope.settings().display_source);
  type(keys, "?");
  BOOST_CHECK(scope.settings().filter.empty());
  type(keys, "/abc\033");  // Escape drops the line
  BOOST_CHECK(scope.settings().filter.empty());
}

BOOST_AUTO_TEST_CASE(include_and_exclude_by_id) {
  ScopeSettings s;
  s.addVars("A");
  Scope scope(s);
  ConsoleKeys keys(scope);
  scope.onMail(mailString("DB_CLIENTS", "pX,pY,", "MOOSDB"), 1);
  scope.onMail(mailDouble("PY_VAR", 1, "pY"), 1);
  type(keys, "+");
  BOOST_CHECK(scope.settings().content_mode == ContentMode::Procs);
  BOOST_CHECK_EQUAL(keys.promptLine(), "Include a process > []");
  type(keys, "a");
  BOOST_CHECK_EQUAL(keys.promptLine(), "Include a process > [a]");
  type(keys, "\r");
  BOOST_CHECK(scope.settings().content_mode == ContentMode::Scoping);
  BOOST_CHECK(scope.wantedSources() == std::set<std::string>{"pY"});
  BOOST_CHECK(scope.processes().processes()[1].mark == ProcessTable::Mark::Included);
  type(keys, "-1\n");
  BOOST_CHECK(scope.processes().isExcluded("pX"));
  type(keys, "-z\n");  // no such ID: nothing happens
  type(keys, "A");
  BOOST_CHECK(scope.wantsAllVariables());
  type(keys, "a");
  BOOST_CHECK(!scope.wantsAllVariables());
  BOOST_CHECK(scope.wantedSources().empty());
}

BOOST_AUTO_TEST_CASE(any_key_sequence_is_survived) {
  ScopeSettings s;
  s.addVars("A, B");
  s.history_var = "H";
  Scope scope(s);
  ConsoleKeys keys(scope);
  scope.onMail(mailString("DB_CLIENTS", "pX,pY,", "MOOSDB"), 1);
  unsigned seed = 12345;
  for (int i = 0; i < 20000; ++i) {
    seed = seed * 1103515245u + 12345u;
    keys.onKey(static_cast<char>((seed >> 16) & 0xFF));
    if (i % 7 == 0) scope.onMail(mailDouble(i % 2 ? "A" : "H", i % 5, i % 3 ? "pX" : "pY"), i);
    if (i % 50 == 0) {
      scopeReport(scope, i);
      keys.promptLine();
    }
  }
  const ScopeSettings& after = scope.settings();
  BOOST_CHECK(after.history_lines >= ScopeSettings::kMinHistory &&
              after.history_lines <= ScopeSettings::kMaxHistory);
  BOOST_CHECK(after.trunc_len >= ScopeSettings::kMinTruncLen &&
              after.trunc_len <= ScopeSettings::kMaxTruncLen);
}
