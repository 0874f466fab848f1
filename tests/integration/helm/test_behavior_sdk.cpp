#include <boost/test/unit_test.hpp>
#include <filesystem>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "OutOfTreeBuild.h"

namespace fs = std::filesystem;
using moos::test::requiredEnv;
using moos::test::runQuietly;

namespace {

// Loads the behavior just built in `dir` and drives a helm with it.
void checkCruiseLoads(const fs::path& dir) {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  loadBehaviorDirectory(dir.string(), registry, report);
  BOOST_REQUIRE_MESSAGE(registry.knows("BHV_Cruise"), dir.string());
  HelmOptions options;
  options.domain.addDomain("course", 0, 359, 360, true);
  options.domain.addDomain("speed", 0, 4, 21);
  options.start_in_drive = true;
  HelmEngine helm(options, registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText("Behavior = BHV_Cruise\n{\n name = c\n speed = 2.4\n}\n",
                                    "c.bhv");
  helm.configure(file);
  BOOST_REQUIRE(helm.getConfigProblems().empty());
  helm.handleMail("NAV_X", 3.0);
  helm.handleMail("NAV_Y", 4.0);
  auto r = helm.iterate(1);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.4, 1e-9);
  bool viewed = false;
  for (const auto& p : r.posts)
    viewed |= p.var == "VIEW_POINT" && p.sval.find("x=3") != std::string::npos;
  BOOST_CHECK(viewed);
}

}  // namespace

BOOST_AUTO_TEST_CASE(builds_against_the_build_tree_and_the_installed_sdk) {
  const std::string build = requiredEnv("MOOSIVP_BUILD");
  const std::string example = requiredEnv("MOOSIVP_SOURCE") + "/tests/integration/helm/sdk_example";
  moos::test::OutOfTreeBuild scratch("ivphelm_sdk_");

  checkCruiseLoads(scratch.build(example, "from_tree", "-DIvPHelm_DIR=" + build));

  const fs::path prefix = scratch.path() / "prefix";
  BOOST_REQUIRE_EQUAL(runQuietly("cmake --install " + build + " --component ivphelm_sdk --prefix " +
                                 prefix.string()),
                      0);
  BOOST_CHECK(fs::exists(prefix / "include/ivphelm/IvPBehavior.h"));
  checkCruiseLoads(
      scratch.build(example, "from_install", "-DCMAKE_PREFIX_PATH=" + prefix.string()));
}
