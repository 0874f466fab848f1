// bench_helm: CPU time of one helm iteration (mail into the info buffer, modes, behaviors,
// solve, posts) for an Alpha-sized helm and for 20 running behaviors. One key=value line
// per case.
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "MBUtils.h"

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The guide's Alpha behaviors as the fixture has them: two waypoint behaviors (one
// surveying, with lead and capture line) and a constant speed.
std::string alphaFixture() {
  std::ifstream in(std::string(MOOSIVP_SHARED_DIR) + "/fixtures/missions/s1_alpha/alpha.bhv");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A mode hierarchy, a heading and a speed preference, a timer.
std::string modesAndConstants() {
  return "initialize DEPLOY = true, RETURN = false\n"
         "set MODE = ACTIVE {\n DEPLOY = true\n} INACTIVE\n"
         "set MODE = SURVEYING {\n MODE = ACTIVE\n RETURN != true\n} RETURNING\n"
         "Behavior = BHV_ConstantHeading\n{\n name = hdg\n condition = MODE == SURVEYING\n"
         " heading = 145\n duration = no-time-limit\n}\n"
         "Behavior = BHV_ConstantSpeed\n{\n name = spd\n condition = MODE == ACTIVE\n"
         " speed = 2\n duration = no-time-limit\n}\n"
         "Behavior = BHV_Timer\n{\n name = tmr\n condition = MODE == RETURNING\n"
         " duration = 10\n}\n";
}

std::string twentyRunning() {
  std::string bhv;
  for (int i = 0; i < 10; ++i) {
    bhv += "Behavior = BHV_ConstantHeading\n{\n name = h" + std::to_string(i) +
           "\n heading = " + std::to_string(20 * i) +
           "\n duration = no-time-limit\n"
           " condition = (DEPLOY = true) and (NAV_SPEED >= 0)\n}\n";
    bhv += "Behavior = BHV_ConstantSpeed\n{\n name = s" + std::to_string(i) +
           "\n speed = " + doubleToStringX(0.3 * i, 1) +
           "\n duration = no-time-limit\n"
           " condition = DEPLOY = true\n}\n";
  }
  return bhv;
}

void bench(const std::string& name, const std::string& bhv, const BehaviorRegistry& registry) {
  HelmOptions options;
  options.domain.addDomain("course", 0, 359, 360);
  options.domain.addDomain("speed", 0, 4, 41);
  options.start_in_drive = true;
  HelmEngine helm(options, registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(bhv, name + ".bhv");
  helm.configure(file);
  if (!helm.getConfigProblems().empty()) {
    std::cout << "name=" << name << " error=" << helm.getConfigProblems()[0] << "\n";
    return;
  }
  helm.handleMail("DEPLOY", "true");
  double t = 0;
  int iterations = 0;
  size_t functions = 0;
  const double start = cpuSeconds();
  while (cpuSeconds() - start < 1.0 || iterations < 100) {
    t += 0.25;
    helm.setCurrTime(t);
    helm.handleMail("NAV_X", 10.0 + t);
    helm.handleMail("NAV_Y", -20.0 - t);
    helm.handleMail("NAV_HEADING", std::fmod(37.0 * t, 360.0));
    helm.handleMail("NAV_SPEED", 1.5);
    const auto result = helm.iterate(t);
    functions = result.behaviors.size();
    ++iterations;
  }
  const double per_iter_us = (cpuSeconds() - start) / iterations * 1e6;
  std::cout << "name=" << name << " behaviors=" << functions << " iterations=" << iterations
            << " iterate_us=" << doubleToString(per_iter_us, 1) << "\n";
}

}  // namespace

int main() {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  for (const auto& dir : behaviorSearchPath({})) loadBehaviorDirectory(dir, registry, report);
  bench("alpha", alphaFixture(), registry);
  bench("modes_and_constants", modesAndConstants(), registry);
  bench("twenty_running", twentyRunning(), registry);
  return 0;
}
