// bench_contacts: CPU time of the contact side.
//   - one helm iteration with N contacts, a BHV_AvoidCollision per contact, every contact
//     within pwt_outer_dist (so every behavior builds a function: the worst case), each
//     reporting once per iteration, as a 4 Hz helm sees 4 Hz node reports;
//   - one contact manager iteration with 200 contacts reporting at 4 Hz (200 reports handled
//     and the alerts, retirement and summaries judged), against its 250 ms budget at 4 Hz.
// One key=value line per case; `--quick` runs each case for a tenth of the time (CTest).
#include <cmath>
#include <ctime>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "ContactManager.h"
#include "HelmEngine.h"
#include "MBUtils.h"
#include "RelativeMotion.h"

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double g_seconds = 2.0;

// Contacts scattered 30 to 180 m around the origin, on random headings at 0.5 to 2.5 m/s.
std::vector<MotionState> scatter(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 360), range(30, 180), speed(0.5, 2.5);
  std::vector<MotionState> out;
  for (int i = 0; i < n; ++i) {
    const double b = angle(rng) * M_PI / 180, r = range(rng);
    out.push_back({r * std::sin(b), r * std::cos(b), angle(rng), speed(rng)});
  }
  return out;
}

// Same-length names: no behavior name may be a prefix of another.
std::string contactName(int i) {
  std::string digits = std::to_string(i);
  return "c" + std::string(3 - digits.size(), '0') + digits;
}

std::string report(const std::string& name, const MotionState& m, double t) {
  return "NAME=" + name + ",X=" + doubleToStringX(m.x, 2) + ",Y=" + doubleToStringX(m.y, 2) +
         ",SPD=" + doubleToStringX(m.speed, 2) + ",HDG=" + doubleToStringX(m.heading, 1) +
         ",TYPE=kayak,TIME=" + doubleToStringX(t, 2);
}

void benchHelm(int n, bool refinery, const BehaviorRegistry& registry) {
  std::string bhv =
      "Behavior = BHV_Waypoint\n{\n name = transit\n pwt = 100\n speed = 2\n"
      " points = 0,500\n}\n";
  for (int i = 0; i < n; ++i)
    bhv += "Behavior = BHV_AvoidCollision\n{\n name = avd_" + contactName(i) +
           "\n pwt = 200\n contact = " + contactName(i) +
           "\n use_refinery = " + (refinery ? "true" : "false") + "\n}\n";
  HelmOptions options;
  options.domain.addDomain("course", 0, 359, 360);
  options.domain.addDomain("speed", 0, 4, 41);
  options.start_in_drive = true;
  options.ownship = "os";
  HelmEngine helm(options, registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(bhv, "contacts.bhv");
  helm.configure(file);
  if (!helm.getConfigProblems().empty()) {
    std::cout << "case=helm contacts=" << n << " error=" << helm.getConfigProblems()[0] << "\n";
    return;
  }
  std::vector<MotionState> contacts = scatter(n, 7);
  double t = 0;
  int iterations = 0;
  size_t functions = 0, pieces = 0;
  const double start = cpuSeconds();
  while (cpuSeconds() - start < g_seconds || iterations < 20) {
    t += 0.25;
    helm.setCurrTime(t);
    helm.handleMail("NAV_X", 0.0);
    helm.handleMail("NAV_Y", 0.0);
    helm.handleMail("NAV_HEADING", 0.0);
    helm.handleMail("NAV_SPEED", 2.0);
    for (int i = 0; i < n; ++i) {
      // Each contact moves on, but stays within range of ownship (wrapped back in).
      MotionState& c = contacts[i];
      c = advanced(c, 0.25);
      if (std::hypot(c.x, c.y) > 190) c.heading = std::fmod(c.heading + 180, 360);
      helm.handleMail("NODE_REPORT", report(contactName(i), c, t));
    }
    const HelmIterationResult r = helm.iterate(t);
    functions = 0;
    pieces = 0;
    for (const auto& b : r.behaviors)
      if (b.produced) {
        ++functions;
        pieces += b.pieces;
      }
    ++iterations;
  }
  const double ms = (cpuSeconds() - start) / iterations * 1e3;
  std::cout << "case=helm contacts=" << n << " refinery=" << (refinery ? 1 : 0)
            << " functions=" << functions << " pieces=" << pieces << " iterations=" << iterations
            << " iterate_ms=" << doubleToString(ms, 2) << "\n";
}

void benchManager(int n) {
  ContactManager mgr("os");
  std::string error;
  mgr.addAlertConfig("id=avd, on_flag=CONTACT_INFO=name=$[VNAME] # contact=$[VNAME]", error);
  mgr.handleAlertRequest("id=avd, alert_range=80, cpa_range=100", "pHelmIvP", error);
  mgr.settings().post_closest_range = true;
  mgr.settings().post_all_ranges = true;
  mgr.handleNav("NAV_X", 0);
  mgr.handleNav("NAV_Y", 0);
  mgr.handleNav("NAV_HEADING", 0);
  mgr.handleNav("NAV_SPEED", 2);
  std::vector<MotionState> contacts = scatter(n, 11);
  double t = 0;
  int iterations = 0;
  size_t posts = 0, alerts = 0;
  const double start = cpuSeconds();
  while (cpuSeconds() - start < g_seconds || iterations < 20) {
    t += 0.25;
    for (int i = 0; i < n; ++i) {
      MotionState& c = contacts[i];
      c = advanced(c, 0.25);
      if (std::hypot(c.x, c.y) > 190) c.heading = std::fmod(c.heading + 180, 360);
      mgr.handleNodeReport(report(contactName(i), c, t), t);
    }
    const Postings p = mgr.iterate(t);
    posts += p.size();
    for (const auto& post : p) alerts += post.var == "CONTACT_INFO";
    ++iterations;
  }
  const double ms = (cpuSeconds() - start) / iterations * 1e3;
  std::cout << "case=contact_manager contacts=" << n << " rate_hz=4 iterations=" << iterations
            << " posts=" << posts << " alerts=" << alerts << " iterate_ms=" << doubleToString(ms, 3)
            << " budget_pct=" << doubleToString(ms / 250 * 100, 2) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--quick") g_seconds = 0.2;
  BehaviorRegistry registry;
  LibraryLoadReport report;
  for (const auto& dir : behaviorSearchPath({})) loadBehaviorDirectory(dir, registry, report);
  for (int n : {10, 50}) benchHelm(n, true, registry);
  for (int n : {10, 50}) benchHelm(n, false, registry);
  benchManager(200);
  return 0;
}
