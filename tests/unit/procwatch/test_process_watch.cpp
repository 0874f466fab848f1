#include <boost/test/unit_test.hpp>

#include "ProcessWatch.h"

namespace {
std::vector<WatchPattern> patterns(const std::string& v, bool allow_var = true) {
  std::string why;
  auto p = parseWatchPatterns(v, allow_var, why);
  BOOST_REQUIRE_MESSAGE(p, why);
  return *p;
}

std::vector<std::string> texts(const std::vector<WatchEvent>& events) {
  std::vector<std::string> out;
  for (const WatchEvent& e : events) out.push_back(e.text());
  return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(patterns_parse_names_prefixes_and_variables) {
  auto p = patterns("pMarinePID:PID_OK, uXMS* ,pBasicContactMgr : BCM_OK");
  BOOST_REQUIRE(p.size() == 3u);
  BOOST_TEST(p[0].name == "pMarinePID");
  BOOST_TEST(p[0].var == "PID_OK");
  BOOST_TEST(p[1].prefix);
  BOOST_TEST(p[1].matches("uXMS_845"));
  BOOST_TEST(p[1].matches("uXMS"));
  BOOST_TEST(!p[1].matches("pXMS"));
  BOOST_TEST(!p[0].matches("pMarinePIDV22"));  // a name without '*' is exact
  BOOST_TEST(p[2].var == "BCM_OK");
  std::string why;
  BOOST_TEST(!parseWatchPatterns("uXMS*:X_OK", true, why));
  BOOST_TEST(why.find("one named process") != std::string::npos);
  BOOST_TEST(!parseWatchPatterns("pA:PA_OK", false, why));
  BOOST_TEST(!parseWatchPatterns(" , ", true, why));
  BOOST_TEST(!parseWatchPatterns("p*A", true, why));
  BOOST_TEST((parseWatchAll("TRUE") == WatchAll::All));
  BOOST_TEST((parseWatchAll("dbclients") == WatchAll::DBClients));
  BOOST_TEST(!parseWatchAll("yes").has_value());
}

BOOST_AUTO_TEST_CASE(presence_death_and_resurrection_in_the_documented_texts) {
  ProcessWatch w;
  w.setSelf("uProcessWatch");
  for (auto& p : patterns("uXMS*", false)) w.addNoWatch(p);
  BOOST_TEST(!w.clientsSeen());
  auto ev = w.updateClients("pHelmIvP,uSimMarine,uProcessWatch,uXMS_845,pMarinePID,");
  BOOST_TEST(
      texts(ev) == (std::vector<std::string>{"Noted to be present: [pHelmIvP]",
                                             "Noted to be present: [uSimMarine]",
                                             "Noted to be present: [pMarinePID]"}),
      boost::test_tools::per_element());
  BOOST_TEST(w.summary() == "All Present");
  BOOST_TEST(w.updateClients("pHelmIvP,uSimMarine,pMarinePID").empty());  // no change
  ev = w.updateClients("pHelmIvP");
  BOOST_TEST(texts(ev) == (std::vector<std::string>{"Process [uSimMarine] is missing.",
                                                    "Process [pMarinePID] is missing."}),
             boost::test_tools::per_element());
  BOOST_TEST(w.summary() == "AWOL: uSimMarine,pMarinePID");
  ev = w.updateClients("pHelmIvP,pMarinePID");
  BOOST_TEST(texts(ev) == std::vector<std::string>{"Resurrected: [pMarinePID]"},
             boost::test_tools::per_element());
  w.updateClients("pHelmIvP");
  w.updateClients("pHelmIvP,pMarinePID,uSimMarine");
  BOOST_TEST(w.summary() == "All Present");
  BOOST_TEST(w.fullSummary() == "pHelmIvP(1/0),uSimMarine(2/1),pMarinePID(3/2)");
  BOOST_TEST(w.procs().size() == 3u);  // neither uXMS_845 nor the watcher itself
}

BOOST_AUTO_TEST_CASE(watch_all_modes_and_inclusion_beating_exclusion) {
  ProcessWatch antler_only;
  antler_only.setWatchAll(WatchAll::Antler);
  antler_only.setAntlerList({"pHelmIvP", "pNodeReporter"});
  antler_only.updateClients("pHelmIvP,pShare");
  BOOST_TEST(antler_only.summary() == "AWOL: pNodeReporter");  // not launched yet
  BOOST_TEST(antler_only.procs().size() == 2u);                // pShare is not watched
  BOOST_TEST(antler_only.procs()[0].reasons() == "ANT DB");
  BOOST_TEST(antler_only.procs()[1].status() == "MISSING");

  ProcessWatch db_only;
  db_only.setWatchAll(WatchAll::DBClients);
  db_only.setAntlerList({"pNodeReporter"});
  db_only.updateClients("pShare");
  BOOST_TEST(db_only.summary() == "All Present");
  BOOST_TEST(db_only.procs().size() == 1u);

  ProcessWatch none;
  none.setWatchAll(WatchAll::None);
  for (auto& p : patterns("pMarinePID:PID_OK")) none.addWatch(p);
  for (auto& p : patterns("pMarine*", false)) none.addNoWatch(p);
  none.setAntlerList({"pMarinePID", "pMarineViewer"});
  BOOST_TEST(none.procs().size() == 1u);
  BOOST_TEST(none.procs()[0].var == "PID_OK");
  BOOST_TEST(none.procs()[0].reasons() == "ANT WATCH");
  none.updateClients("pMarineViewer,pOther");
  BOOST_TEST(none.summary() == "AWOL: pMarinePID");
  BOOST_TEST(none.fullSummary() == "pMarinePID(0/0)");
}

BOOST_AUTO_TEST_CASE(an_excused_process_is_not_missing) {
  ProcessWatch w;
  w.updateClients("uTimerScript,pHelmIvP");
  BOOST_TEST(!w.excuse("uTimerScript", "pHelmIvP"));  // not its own posting
  BOOST_TEST(!w.excuse("pNobody", "pNobody"));        // not watched
  BOOST_TEST(w.excuse("uTimerScript", "uTimerScript"));
  auto ev = w.updateClients("pHelmIvP");
  BOOST_TEST(texts(ev) == std::vector<std::string>{"Process [uTimerScript] is gone but excused."},
             boost::test_tools::per_element());
  BOOST_TEST(w.summary() == "All Present");
  BOOST_TEST(w.procs()[0].status() == "EXCUSED");
  w.updateClients("pHelmIvP,uTimerScript");  // back again: the excuse is used up
  w.updateClients("pHelmIvP");
  BOOST_TEST(w.summary() == "AWOL: uTimerScript");
}

BOOST_AUTO_TEST_CASE(cpu_loads_keep_the_latest_and_the_maximum) {
  ProcessWatch w;
  w.updateClients("pHelmIvP");
  w.noteCpuLoad("pHelmIvP", 0.51);
  w.noteCpuLoad("pHelmIvP", 0.31);
  w.noteCpuLoad("pUnwatched", 3);
  BOOST_REQUIRE(w.procs()[0].cpu_load);
  BOOST_TEST(*w.procs()[0].cpu_load == 0.31);
  BOOST_TEST(w.procs()[0].max_cpu_load == 0.51);
}
