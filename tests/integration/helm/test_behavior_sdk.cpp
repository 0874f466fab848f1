#define BOOST_TEST_MODULE behavior_sdk
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"

namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  BOOST_REQUIRE_MESSAGE(v, name);
  return v;
}

// A scratch folder removed when the test ends.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("ivphelm_sdk_" + std::to_string(::getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

int run(const std::string& command) {
  BOOST_TEST_MESSAGE(command);
  return std::system((command + " > /dev/null 2>&1").c_str());
}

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
  const std::string build = env("MOOSIVP_BUILD");
  const std::string example = env("MOOSIVP_SOURCE") + "/tests/integration/helm/sdk_example";
  ScratchDir scratch;

  const fs::path from_tree = scratch.path / "from_tree";
  BOOST_REQUIRE_EQUAL(
      run("cmake -S " + example + " -B " + from_tree.string() + " -DIvPHelm_DIR=" + build), 0);
  BOOST_REQUIRE_EQUAL(run("cmake --build " + from_tree.string()), 0);
  checkCruiseLoads(from_tree);

  const fs::path prefix = scratch.path / "prefix";
  BOOST_REQUIRE_EQUAL(
      run("cmake --install " + build + " --component ivphelm_sdk --prefix " + prefix.string()), 0);
  BOOST_CHECK(fs::exists(prefix / "include/ivphelm/IvPBehavior.h"));
  const fs::path from_install = scratch.path / "from_install";
  BOOST_REQUIRE_EQUAL(run("cmake -S " + example + " -B " + from_install.string() +
                          " -DCMAKE_PREFIX_PATH=" + prefix.string()),
                      0);
  BOOST_REQUIRE_EQUAL(run("cmake --build " + from_install.string()), 0);
  checkCruiseLoads(from_install);
}
