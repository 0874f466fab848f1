// What the mission tests share: a scratch folder per run, a launcher stopped on every way
// out, a free port, the real fixture missions copied with their viewer left out, a wire
// client that waits for a condition on the DB, pokes through uPokeDB, and the run's .alog
// read back with our aloggrep.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "MOOSMsg.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace mission_test {

std::string env(const char* name);                   // "" when unset
std::string sourceDir();                             // $MOOSIVP_SOURCE
std::string fixtureDir(const std::string& mission);  // $MOOSIVP_SHARED/fixtures/missions/<m>

// A fresh folder under the system's temporary directory, removed at the end of the test
// (kept when KEEP_MISSION_DIRS is set, for a look at a failed run).
struct TempDir {
  TempDir();
  ~TempDir();
  std::string path;
};

// Stops a launcher on every way out of a test, giving it time to stop its own children
// (pAntler signals each app and waits for it) before anything is SIGKILLed.
struct StopGuard {
  moos::test::TestProcess& process;
  ~StopGuard();
};

std::string slurp(const std::string& path);
// A TCP port nobody listens on now (the kernel's pick, released again).
int freePort();

// Copies the fixture mission's files into `dir`: every file of the folder, the .moos
// without the Run lines of `left_out` (GUI apps). Returns the .moos file's name.
std::string copyFixtureMission(const std::string& mission, const std::string& dir,
                               const std::vector<std::string>& left_out);

// pAntler on `moos_file` in `dir` at `warp`, on `port` and `community` (its overloads).
std::unique_ptr<moos::test::TestProcess> startAntler(const std::string& dir,
                                                     const std::string& moos_file,
                                                     const std::string& warp, int port,
                                                     const std::string& community);

// Connects a wire client to the DB on `port`, retrying while it starts.
std::unique_ptr<moos::test::WireTestClient> connectTo(int port, const std::string& name);
// Collects mail (keeping the connection alive) until `done` holds for one message or time
// runs out; true if it held.
bool waitFor(moos::test::WireTestClient& c, const std::function<bool(const CMOOSMsg&)>& done,
             double timeout_s);
// One of our missions, missions/<mission>/launch.sh WARP --nogui --dir=DIR [extra...], run
// to its end (the grade): the test fails unless it exits 0 (pass) within `timeout_s`.
// Returns what it printed.
std::string runLaunch(const std::string& mission, const std::string& dir, const std::string& warp,
                      double timeout_s, const std::vector<std::string>& extra = {});
std::string launchScript(const std::string& mission);  // $MOOSIVP_SOURCE/missions/<m>/launch.sh

// Pokes through uPokeDB with the mission file, as a user would: its time stamps follow the
// mission's warp (a client stamping unwarped time would be ignored as stale).
void poke(const std::string& mission_file, const std::vector<std::string>& pairs);

struct LogEntry {
  double time = 0;
  std::string var;
  std::string val;
};
// The first .alog under `dir` whose name starts with `prefix` (LOG_ABE, XLOG_SHORESIDE: pLogger
// names the file as its folder); "" when there is none yet.
std::string findAlog(const std::string& dir, const std::string& prefix = "");
// The log's entries for `vars`, sorted by time, read with our aloggrep.
std::vector<LogEntry> readLog(const std::string& alog, const std::vector<std::string>& vars);

struct Point {
  double x = 0, y = 0;
};
double dist(Point a, Point b);
Point parsePoint(const std::string& s);  // "x,y"; fails the test on anything else
// The vehicle's track from the log's NAV_X/NAV_Y pairs.
std::vector<Point> track(const std::vector<LogEntry>& log);
// The grading flags of our missions (missions/*.bhv): WPT_HIT (the point) then, where the
// mission posts it, WPT_HIT_POS (the vehicle) per arrival, RETURN_HOME_POS per arrival home.
// Checks the arrivals' order, each within the slip radius (10 m), home within 8 m of (0,0),
// the helm in DRIVE, pMissionEval's pass and no BHV_ERROR.
extern const std::vector<std::string> kGradedRunVars;
void checkGradedRun(const std::vector<LogEntry>& log, const std::vector<std::string>& expected,
                    size_t expected_homecomings);
// Fails the test for each BHV_ERROR in the log before `until` (log time).
void noBehaviorErrors(const std::vector<LogEntry>& log, double until = 1e300);

// One fixture mission launched headless in a scratch folder (viewer left out) on a free
// port and its own community, with an operator connection to its DB.
struct FixtureRun {
  // `left_out`: the Run lines dropped from the copy (the viewer; the reference runs'
  // HOW.md drop others too).
  FixtureRun(const std::string& mission, const std::string& warp,
             const std::vector<std::string>& left_out = {"pMarineViewer"});

  // The helm is up and parked, then the viewer's DEPLOY button.
  void deploy();
  // The copy pAntler launched from, with its overloads (port, community, warp).
  std::string launched() const { return dir.path + "/" + moos_file + "++"; }
  bool waitForValue(const std::string& var, const std::string& value, double timeout_s);
  // Ends the run (pAntler stops every app, pLogger closes its file) and reads the log.
  std::vector<LogEntry> finish(const std::vector<std::string>& vars);

  TempDir dir;
  std::string moos_file;
  int port;
  std::unique_ptr<moos::test::TestProcess> antler;
  StopGuard guard;
  std::unique_ptr<moos::test::WireTestClient> op;
};

// The original's reference log of a fixture mission ($MOOSIVP_SHARED/fixtures/logs/
// <mission>/, HOW.md there says how it was run), unpacked into `dir`: its path there.
std::string referenceAlog(const std::string& mission, const std::string& dir);

}  // namespace mission_test
