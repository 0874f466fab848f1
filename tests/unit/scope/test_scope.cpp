#include <boost/test/unit_test.hpp>

#include "Scope.h"
#include "scope_test_mail.h"

namespace {
ScopeSettings withVars(std::initializer_list<const char*> vars) {
  ScopeSettings s;
  for (const char* v : vars) s.addVars(v);
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(rows_are_the_scope_list_in_name_order_with_virgins) {
  Scope scope(withVars({"NAV_Y, NAV_X", "DEPLOY"}));
  scope.onMail(mailDouble("NAV_X", 0), 1);
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"DEPLOY", "NAV_X", "NAV_Y"}));
  BOOST_CHECK(!scope.latest("DEPLOY"));
  scope.settings().display_virgins = false;
  BOOST_CHECK(scope.scopingRows() == std::vector<std::string>{"NAV_X"});
}

BOOST_AUTO_TEST_CASE(wanted_subscriptions_include_own_variables_and_history_var) {
  ScopeSettings s = withVars({"A"});
  s.history_var = "H";
  s.addSources("pHelmIvP");
  Scope scope(s);
  auto vars = scope.wantedVariables();
  for (const char* v : {"A", "H", "DB_UPTIME", "DB_CLIENTS", "PROC_WATCH_SUMMARY"})
    BOOST_CHECK(vars.count(v));
  BOOST_CHECK(scope.wantedSources() == std::set<std::string>{"pHelmIvP"});
  BOOST_CHECK(!scope.wantsAllVariables());
  // The history variable is on the scope list too (53.4.5).
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"A", "H"}));
}

BOOST_AUTO_TEST_CASE(variables_of_a_scoped_source_join_and_stay) {
  ScopeSettings s;
  s.addSources("pHelmIvP");
  Scope scope(s);
  BOOST_CHECK(scope.onMail(mailDouble("DESIRED_SPEED", 2, "pHelmIvP"), 1));
  BOOST_CHECK(!scope.onMail(mailDouble("OTHER", 2, "uSim"), 1));
  scope.onMail(mailDouble("DESIRED_SPEED", 3, "uPokeDB"), 2);  // another writer: still shown
  BOOST_CHECK(scope.scopingRows() == std::vector<std::string>{"DESIRED_SPEED"});
  BOOST_CHECK(scope.wantedVariables().count("DESIRED_SPEED"));
  BOOST_CHECK_EQUAL(scope.latest("DESIRED_SPEED")->GetSource(), "uPokeDB");
}

BOOST_AUTO_TEST_CASE(display_all_shows_everything_heard) {
  Scope scope;
  scope.settings().display_all = true;
  BOOST_CHECK(scope.wantsAllVariables());
  BOOST_CHECK(scope.onMail(mailDouble("B", 1), 1));
  scope.onMail(mailDouble("A", 1), 1);
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"A", "B"}));
}

BOOST_AUTO_TEST_CASE(filter_and_empty_string_mask) {
  Scope scope(withVars({"NAV_X", "NAV_Y", "DEPLOY", "EMPTY"}));
  scope.onMail(mailString("EMPTY", ""), 1);
  scope.settings().filter = "NAV";
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"NAV_X", "NAV_Y"}));
  scope.settings().filter.clear();
  scope.settings().display_empty_strings = false;
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"DEPLOY", "NAV_X", "NAV_Y"}));
}

BOOST_AUTO_TEST_CASE(excluded_process_hides_what_it_wrote_last) {
  Scope scope(withVars({"A", "B"}));
  scope.onMail(mailString("DB_CLIENTS", "pX,pY,", "MOOSDB_alpha"), 1);
  scope.onMail(mailDouble("A", 1, "pX"), 1);
  scope.onMail(mailDouble("B", 1, "pY"), 1);
  scope.excludeProcess("pX");
  BOOST_CHECK(scope.scopingRows() == std::vector<std::string>{"B"});
  scope.onMail(mailDouble("A", 2, "pY"), 2);  // written by someone else: shown again
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"A", "B"}));
}

BOOST_AUTO_TEST_CASE(included_process_brings_its_variables_and_revert_drops_them) {
  Scope scope(withVars({"A"}));
  scope.onMail(mailString("DB_CLIENTS", "pX,", "MOOSDB_alpha"), 1);
  scope.onMail(mailDouble("PX_OUT", 1, "pX"), 1);
  BOOST_CHECK(scope.scopingRows() == std::vector<std::string>{"A"});
  scope.includeProcess("pX");
  BOOST_CHECK(scope.wantedSources() == std::set<std::string>{"pX"});
  BOOST_CHECK(scope.scopingRows() == (std::vector<std::string>{"A", "PX_OUT"}));
  scope.settings().display_all = true;
  scope.revertToStartup();
  BOOST_CHECK(!scope.wantsAllVariables());
  BOOST_CHECK(scope.wantedSources().empty());
  BOOST_CHECK(scope.scopingRows() == std::vector<std::string>{"A"});
}

BOOST_AUTO_TEST_CASE(db_start_time_from_db_uptime) {
  Scope scope;
  scope.setFallbackStartTime(50);
  BOOST_CHECK_EQUAL(scope.dbStartTime(), 50);
  scope.onMail(mailDouble("DB_UPTIME", 30, "MOOSDB_alpha", 1030), 1);
  BOOST_CHECK_EQUAL(scope.dbStartTime(), 1000);
  scope.setFallbackStartTime(60);
  BOOST_CHECK_EQUAL(scope.dbStartTime(), 1000);
}

BOOST_AUTO_TEST_CASE(what_counts_as_a_change_depends_on_the_content_mode) {
  ScopeSettings s = withVars({"A"});
  s.history_var = "H";
  Scope scope(s);
  BOOST_CHECK(scope.onMail(mailDouble("A", 1), 1));
  scope.settings().content_mode = ContentMode::History;
  BOOST_CHECK(!scope.onMail(mailDouble("A", 1), 1));
  BOOST_CHECK(scope.onMail(mailDouble("H", 1), 1));
  scope.settings().content_mode = ContentMode::Procs;
  BOOST_CHECK(scope.onMail(mailString("DB_CLIENTS", "a,"), 1));
  BOOST_CHECK(scope.onMail(mailString("PROC_WATCH_SUMMARY", "All Present"), 1));
  BOOST_CHECK_EQUAL(*scope.procWatchSummary(), "All Present");
  BOOST_CHECK_EQUAL(scope.history().entries().size(), 1u);
}
