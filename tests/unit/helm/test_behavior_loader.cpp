#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"

namespace fs = std::filesystem;

namespace {

std::string pluginDir() {
  const char* dir = std::getenv("TEST_BEHAVIOR_DIR");
  BOOST_REQUIRE(dir);
  return dir;
}

}  // namespace

BOOST_AUTO_TEST_CASE(loads_plugins_and_reports_bad_ones) {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  loadBehaviorDirectory(pluginDir(), registry, report);
  BOOST_CHECK(registry.knows("BHV_TestPlugin"));
  BOOST_CHECK(!registry.knows("BHV_NoFactory"));
  BOOST_REQUIRE_EQUAL(report.errors.size(), 1u);
  BOOST_CHECK(report.errors[0].find("libBHV_NoFactory.so: no createBehavior() factory") !=
              std::string::npos);
  BOOST_CHECK(std::find(report.lines.begin(), report.lines.end(),
                        "  About to load behavior library: BHV_TestPlugin ... SUCCESS") !=
              report.lines.end());

  IvPDomain domain;
  domain.addDomain("speed", 0, 3, 16);
  auto created = registry.create("BHV_TestPlugin", domain);
  BOOST_REQUIRE(created.behavior);
  BOOST_CHECK_EQUAL(created.behavior->getDescriptor(), "test_plugin");
  BOOST_CHECK_EQUAL(created.behavior->getBehaviorType(), "BHV_TestPlugin");
}

BOOST_AUTO_TEST_CASE(garbage_library_and_missing_directory) {
  const fs::path dir = fs::temp_directory_path() / ("bhv_garbage_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "libBHV_Garbage.so") << "not an ELF file";
  BehaviorRegistry registry;
  LibraryLoadReport report;
  loadBehaviorDirectory(dir.string(), registry, report);
  loadBehaviorDirectory((dir / "nope").string(), registry, report);
  fs::remove_all(dir);
  BOOST_REQUIRE_EQUAL(report.errors.size(), 2u);
  BOOST_CHECK(report.errors[0].find("libBHV_Garbage.so") != std::string::npos);
  BOOST_CHECK(report.errors[1].find("not a directory") != std::string::npos);
  BOOST_CHECK(!registry.knows("BHV_Garbage"));
}

BOOST_AUTO_TEST_CASE(search_path_order) {
  ::setenv("IVP_BEHAVIOR_DIRS", "/a:/b", 1);
  const auto dirs = behaviorSearchPath({"/c", "/a"});
  ::unsetenv("IVP_BEHAVIOR_DIRS");
  BOOST_REQUIRE_GE(dirs.size(), 4u);
  BOOST_CHECK_EQUAL(dirs[0], "/a");
  BOOST_CHECK_EQUAL(dirs[1], "/b");
  BOOST_CHECK_EQUAL(dirs[2], "/c");
}

BOOST_AUTO_TEST_CASE(plugin_drives_the_helm_and_a_throwing_plugin_is_caught) {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  loadBehaviorDirectory(pluginDir(), registry, report);
  HelmOptions options;
  options.domain.addDomain("speed", 0, 3, 16);
  options.start_in_drive = true;
  {
    HelmEngine helm(options, registry);
    BehaviorFile file;
    BehaviorFileReader(file).readText("Behavior = BHV_TestPlugin\n{\n name = p\n speed = 1.4\n}\n",
                                      "p.bhv");
    helm.configure(file);
    BOOST_REQUIRE(helm.getConfigProblems().empty());
    BOOST_CHECK_EQUAL(helm.getConfigReport()[0],
                      "    InitializeBehavior: found dynamic behavior BHV_TestPlugin");
    auto r = helm.iterate(1);
    BOOST_CHECK(r.decided);
    BOOST_CHECK_CLOSE(r.decision["speed"], 1.4, 1e-6);
  }
  {
    HelmEngine helm(options, registry);
    BehaviorFile file;
    BehaviorFileReader(file).readText("Behavior = BHV_TestPlugin\n{\n name = p\n throw = true\n}\n",
                                      "p.bhv");
    helm.configure(file);
    auto r = helm.iterate(1);
    BOOST_CHECK(!r.decided);
    BOOST_CHECK_EQUAL(r.allstop, "BehaviorError");
    bool error = false;
    for (const auto& p : r.posts)
      error |= p.var == "BHV_ERROR" && p.sval == "p threw: plugin failure";
    BOOST_CHECK(error);
    r = helm.iterate(2);
    BOOST_CHECK_EQUAL(r.allstop, "BehaviorError");
  }
}
