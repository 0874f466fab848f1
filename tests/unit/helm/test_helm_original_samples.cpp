// The helm's strings against what the original posted in the same situation
// (../shared/spec/original-samples): IVPHELM_SUMMARY, IVPHELM_LIFE_EVENT and the appcast body.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "HelmReport.h"
#include "HelmSummary.h"
#include "LifeEvent.h"

namespace {

std::string sample(const std::string& name) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  std::ifstream in(std::string(shared) + "/spec/original-samples/" + name);
  BOOST_REQUIRE_MESSAGE(in, name);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!text.empty() && text.back() == '\n') text.pop_back();  // added by the capture
  return text;
}

IvPDomain alphaDomain() {
  IvPDomain d;
  d.addDomain("speed", 0, 4, 41);
  d.addDomain("course", 0, 359, 360);
  return d;
}

}  // namespace

// Alpha's first DRIVE iteration: waypt_survey active with 30 pieces.
BOOST_AUTO_TEST_CASE(first_summary_is_the_originals) {
  HelmStatus s;
  const double utc = 17979051096.17;
  s.iteration = 1;
  s.utc_time = utc;
  s.ofnum = 1;
  s.pieces_formed = 30;
  s.domain = alphaDomain();
  s.decided = true;
  s.decision = {{"speed", 1.2}, {"course", 109}};
  s.active = {BehaviorStatus{"waypt_survey", 0, utc, 100, 30, "0/0"}};
  s.idle = {BehaviorStatus{"waypt_return", 0, utc, 100, 0, "0/0"},
            BehaviorStatus{"const_speed", 0, utc, 200, 0, "0/0"}};
  HelmSummary summary;
  BOOST_CHECK_EQUAL(summary.journal(s), sample("IVPHELM_SUMMARY.txt"));
  // The next iteration, unchanged but for the time: the journal's two fixed fields.
  s.iteration = 2;
  s.utc_time = utc + 0.25;
  BOOST_CHECK_EQUAL(summary.journal(s), "iter=2,utc_time=17979051096.42");
}

BOOST_AUTO_TEST_CASE(life_event_is_the_originals) {
  const LifeEvent e{35.03, 1, "waypt_survey", "BHV_Waypoint", "spawn", "helm_startup"};
  BOOST_CHECK_EQUAL(e.toString(), sample("IVPHELM_LIFE_EVENT.txt"));
}

// The sample's appcast: iteration 1535 of Alpha, returning home.
BOOST_AUTO_TEST_CASE(appcast_body_is_the_originals) {
  const std::string appcast = sample("pHelmIvP.txt");
  const size_t from = appcast.find("messages=") + 9;
  const std::string body = appcast.substr(from, appcast.find("!@#", from) - from);

  HelmStatus s;
  s.iteration = 1535;
  s.time = 422.33;
  s.ofnum = 1;
  s.pieces_formed = 28;
  s.max_solve_time = s.max_create_time = s.max_loop_time = 0.01;
  s.total_create_time = 0.24;
  s.domain = alphaDomain();
  s.decided = true;
  s.decision = {{"speed", 2}, {"course", 277}};
  s.active = {BehaviorStatus{"waypt_return", 405.23, 0, 100, 28, "0/0"}};
  s.idle = {BehaviorStatus{"waypt_survey", 405.23, 0, 100, 0, "0/0"},
            BehaviorStatus{"const_speed", 35.02, 0, 200, 0, "0/0"}};
  // The long values as the table shortens them: their first 27 and last 26 characters.
  auto longValue = [](const std::string& head, const std::string& tail) {
    return head + "-the-middle-the-table-leaves-out-" + tail;
  };
  auto post = [&](const char* var, const char* bhv, double time, unsigned long iter,
                  const std::string& value) {
    s.posts[var] = BehaviorPost{bhv, time, iter, value};
  };
  post("BHV_SETTINGS", "waypt_return", 35.03, 1,
       longValue("type=BHV_Waypoint,name=wayp", "us=8,crs_spd_zaic_ratio=50"));
  post("BHV_STATUS", "waypt_return", 408.5, 1480,
       longValue("name=waypt_return,pwt=100.0", "8,state=active,updates=0/0"));
  post("BHV_WARNING", "waypt_return", 35.03, 1,
       "waypt_return: No waypts given. Set val to empty if intentional");
  post("CINFO", "waypt_survey", 404.99, 1466, "151.76,-44.494");
  post("CRUISE_SPD", "waypt_survey", 35.03, 1, "3");
  post("CYCLE_INDEX", "waypt_survey", 404.99, 1466, "1");
  post("INFO", "waypt_survey", 35.03, 1, "BHV_Waypoint");
  post("NEXT", "waypt_survey", 344.63, 1226, "150,-40");
  post("OSPOS", "waypt_survey", 404.99, 1466, "151.76,-44.494");
  post("PREV", "waypt_survey", 404.99, 1466, "150,-40");
  post("RETURN", "waypt_survey", 404.99, 1466, "true");
  post("SUMMARY", "waypt_survey", 404.99, 1466, "speed=3,time=369.706");
  post("TEST", "waypt_survey", 404.99, 1466, "150,-40");
  post("VIEW_POINT", "waypt_return", 405.24, 1467, "x=0,y=0,active=false,label=alpha's trackpt");
  post("VIEW_SEGLIST", "waypt_return", 405.24, 1467,
       longValue("pts={0,-20},label=alpha_way", ",vertex_size=3,edge_size=1"));
  post("WPT_EFF_DIST_ALL", "waypt_survey", 404.99, 1466, "0.94547");
  post("WPT_EFF_DIST_LEG", "waypt_survey", 404.99, 1466, "0.95165");
  post("WPT_EFF_SUMM_ALL", "waypt_survey", 404.99, 1466,
       longValue("vname=alpha, bhv_name=waypt", "1.6, efficiency_time=0.356"));
  post("WPT_EFF_SUMM_LEG", "waypt_survey", 404.99, 1466,
       longValue("vname=alpha, bhv_name=waypt", "0.4, efficiency_time=0.358"));
  post("WPT_EFF_TIME_ALL", "waypt_survey", 404.99, 1466, "0.35624");
  post("WPT_EFF_TIME_LEG", "waypt_survey", 404.99, 1466, "0.35781");
  post("WPT_INDEX", "waypt_return", 405.24, 1467, "0");
  post("WPT_ODO", "waypt_return", 422.08, 1534, "31.95608");
  post("WPT_STAT", "waypt_return", 422.08, 1534,
       longValue("vname=alpha,behavior-name=w", "0,cycles=0,dist=124,eta=62"));

  // The appcast joins the report's lines with "!@" and ends the text with a newline.
  std::string ours;
  for (const auto& line : helmReportLines(s, false)) ours += line + "!@";
  BOOST_CHECK_EQUAL(ours, body);
}
