// The guide's SimpleWaypoint example (ch. 13), in simple_waypoint/, configured and built out
// of tree against the build tree's SDK package, loaded by name and driven by a helm on the
// guide's alder.bhv (Listing 13.8) with scripted navigation mail.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "OutOfTreeBuild.h"

namespace fs = std::filesystem;
using moos::test::requiredEnv;

namespace {

const VarDataPair* lastPost(const HelmIterationResult& r, const std::string& var) {
  const VarDataPair* found = nullptr;
  for (const auto& p : r.posts)
    if (p.var == var) found = &p;
  return found;
}

// Degrees between two headings, in [0, 180].
double headingGap(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

void sendNav(HelmEngine& helm, double x, double y, double hdg, double spd) {
  helm.handleMail("NAV_X", x);
  helm.handleMail("NAV_Y", y);
  helm.handleMail("NAV_HEADING", hdg);
  helm.handleMail("NAV_SPEED", spd);
}

struct Fixture {
  static fs::path built;  // folder holding libBHV_SimpleWaypoint.so, built once
  static std::unique_ptr<moos::test::OutOfTreeBuild> scratch;

  BehaviorRegistry registry;
  std::unique_ptr<HelmEngine> helm;

  Fixture() {
    if (built.empty()) {
      scratch = std::make_unique<moos::test::OutOfTreeBuild>("simple_wpt_sdk_");
      const fs::path dir =
          scratch->build(requiredEnv("MOOSIVP_SOURCE") + "/tests/integration/helm/simple_waypoint",
                         "build", "-DIvPHelm_DIR=" + requiredEnv("MOOSIVP_BUILD"));
      BOOST_REQUIRE(fs::exists(dir / "libBHV_SimpleWaypoint.so"));
      built = dir;
    }
    LibraryLoadReport report;
    loadBehaviorDirectory(built.string(), registry, report);
    BOOST_REQUIRE_MESSAGE(report.errors.empty(), report.errors.front());
    BOOST_REQUIRE(registry.knows("BHV_SimpleWaypoint"));
  }

  void startHelm(const std::string& bhv_text) {
    HelmOptions options;
    options.domain.addDomain("course", 0, 359, 360, true);
    options.domain.addDomain("speed", 0, 4, 21);
    options.start_in_drive = true;
    helm = std::make_unique<HelmEngine>(options, registry);
    BehaviorFile file;
    BehaviorFileReader(file).readText(bhv_text, "test.bhv");
    helm->configure(file);
    BOOST_REQUIRE(helm->getConfigProblems().empty());
  }
};
fs::path Fixture::built;
std::unique_ptr<moos::test::OutOfTreeBuild> Fixture::scratch;

struct Cleanup {
  ~Cleanup() { Fixture::scratch.reset(); }
};
BOOST_TEST_GLOBAL_FIXTURE(Cleanup);

}  // namespace

BOOST_FIXTURE_TEST_CASE(one_point_heads_for_it_and_completes, Fixture) {
  startHelm(
      "Behavior = BHV_SimpleWaypoint\n{\n name = wpt\n ptx = 100\n pty = 100\n"
      " speed = 1.6\n radius = 5\n endflag = ARRIVED = true\n}\n");
  double t = 1;
  sendNav(*helm, 0, 0, 270, 0);
  auto r = helm->iterate(t++);
  BOOST_REQUIRE(r.decided);
  const VarDataPair* hdg = lastPost(r, "DESIRED_HEADING");
  BOOST_REQUIRE(hdg);
  BOOST_CHECK_LE(headingGap(hdg->dval, 45), 1.0);  // north-east, to (100,100)
  const VarDataPair* spd = lastPost(r, "DESIRED_SPEED");
  BOOST_REQUIRE(spd);
  BOOST_CHECK_CLOSE(spd->dval, 1.6, 1e-6);
  const VarDataPair* view = lastPost(r, "VIEW_POINT");
  BOOST_REQUIRE(view);
  BOOST_CHECK_EQUAL(view->sval.rfind("x=100,y=100,", 0), 0u);
  BOOST_CHECK(view->sval.find("source=wpt") != std::string::npos);
  BOOST_CHECK(view->sval.find("active=false") == std::string::npos);

  // From the other side of the point the heading turns around.
  sendNav(*helm, 200, 100, 45, 1.6);
  r = helm->iterate(t++);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_LE(headingGap(r.decision["course"], 270), 1.0);

  // Inside the radius: complete, endflag posted, the point is erased.
  sendNav(*helm, 98, 97, 45, 1.6);
  r = helm->iterate(t++);
  const VarDataPair* flag = lastPost(r, "ARRIVED");
  BOOST_REQUIRE(flag);
  BOOST_CHECK_EQUAL(flag->valueText(), "true");
  view = lastPost(r, "VIEW_POINT");
  BOOST_REQUIRE(view);
  BOOST_CHECK(view->sval.find("active=false") != std::string::npos);
}

BOOST_FIXTURE_TEST_CASE(alder_mission_transit_with_zaic_then_return_with_reflector, Fixture) {
  std::ifstream in(requiredEnv("MOOSIVP_SOURCE") +
                   "/tests/integration/helm/simple_waypoint/alder.bhv");
  std::stringstream text;
  text << in.rdbuf();
  BOOST_REQUIRE(!text.str().empty());
  startHelm(text.str());
  double t = 1;

  // Idle until deployed: no decision, the point is posted inactive.
  sendNav(*helm, 0, 0, 0, 0);
  auto r = helm->iterate(t++);
  BOOST_CHECK(!r.decided);

  helm->handleMail("DEPLOY", "true");
  sendNav(*helm, 0, 0, 0, 0);
  r = helm->iterate(t++);
  BOOST_REQUIRE(r.decided);
  const double to_point = std::atan2(60.0, -40.0) * 180 / M_PI;  // 123.7: toward (60,-40)
  const VarDataPair* hdg = lastPost(r, "DESIRED_HEADING");
  BOOST_REQUIRE(hdg);
  BOOST_CHECK_LE(headingGap(hdg->dval, to_point), 1.0);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.0, 1e-6);

  // Part way along, still heading for the point.
  sendNav(*helm, 30, -10, 124, 2);
  r = helm->iterate(t++);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_LE(headingGap(r.decision["course"], std::atan2(30.0, -30.0) * 180 / M_PI), 1.0);

  // Within 8 m of (60,-40): the transit completes and its endflag starts the return.
  sendNav(*helm, 55, -36, 124, 2);
  r = helm->iterate(t++);
  const VarDataPair* ret = lastPost(r, "RETURN");
  BOOST_REQUIRE(ret);
  BOOST_CHECK_EQUAL(ret->valueText(), "true");

  // The helm learns its own flags back from the MOOSDB, as pHelmIvP does: echo it. The
  // return behavior (Reflector over AOF_SimpleWaypoint) then heads back toward (0,0).
  helm->handleMail("RETURN", ret->valueText());
  sendNav(*helm, 55, -36, 124, 2);
  r = helm->iterate(t++);
  BOOST_REQUIRE(r.decided);
  const double home = std::atan2(-55.0, 36.0) * 180 / M_PI + 360;  // 303.2
  BOOST_TEST_MESSAGE("reflector: course " << r.decision["course"] << " speed "
                                          << r.decision["speed"] << ", wanted " << home);
  BOOST_CHECK_LE(headingGap(r.decision["course"], home), 10.0);
  BOOST_CHECK_LE(std::fabs(r.decision["speed"] - 2.0), 0.4);
}
