#include "RunLaunch.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

// Run inside the namespace (when isolated) by bash, with the run's arguments as "$@".
const char* const kOriginalStyleScript = R"script(
if [ -n "$MATRIX_ISOLATED" ]; then
  ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || exit 97
fi
cd "$MATRIX_WORK" || exit 98
./launch.sh --xlaunched --nogui "$@" > ../launch.log 2>&1 || { echo "launch.sh failed"; exit 96; }
q=$MATRIX_QUERY
[ -n "$q" ] || q=$(ls targ_shoreside.moos targ_*.moos *.moos 2>/dev/null | head -1)
[ -n "$q" ] || { echo "no mission file to query"; "$MATRIX_BIN/ktm" > ../ktm.log 2>&1; exit 95; }
"$MATRIX_BIN/uQueryDB" "$q" --condition="$MATRIX_FINISH" --moos_quiet > ../query.log 2>&1
rc=$?
"$MATRIX_BIN/ktm" > ../ktm.log 2>&1
echo "finish=$([ $rc = 0 ] && echo finished || echo "query_exit_$rc")"
exit $rc
)script";

}  // namespace

std::string runWorkFolder(const MatrixMission& mission, const MatrixRun& run) {
  return mission.ours ? run.dir : (fs::path(run.dir) / "mission").string();
}

bool prepareRunFolder(const MatrixMission& mission, const MatrixRun& run, std::string& error) {
  std::error_code ec;
  fs::create_directories(run.dir, ec);
  if (ec) return error = run.dir + ": " + ec.message(), false;
  if (mission.ours) return true;
  // The original's scripts write their targ files and logs into the mission folder.
  fs::copy(mission.folder, runWorkFolder(mission, run),
           fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
  if (ec) return error = "copying " + mission.folder + ": " + ec.message(), false;
  return true;
}

RunLaunch runLaunch(const MatrixMission& mission, const MatrixRun& run,
                    const MatrixOptions& options, const std::string& bin, bool isolate) {
  RunLaunch l;
  l.cwd = run.dir;
  const char* path = std::getenv("PATH");
  l.env = {{"MOOSIVP_BIN", bin}, {"PATH", bin + ":" + (path ? path : "/usr/bin:/bin")}};
  if (mission.ours) {
    l.argv = {"/bin/bash", mission.launch};
    l.argv.insert(l.argv.end(), run.args.begin(), run.args.end());
    l.argv.push_back("--nogui");
    l.argv.push_back("--dir=" + run.dir);
    return l;
  }
  l.env.push_back({"MATRIX_WORK", runWorkFolder(mission, run)});
  l.env.push_back({"MATRIX_BIN", bin});
  l.env.push_back({"MATRIX_FINISH", options.finish});
  l.env.push_back({"MATRIX_QUERY", options.query});
  if (isolate) {
    l.env.push_back({"MATRIX_ISOLATED", "1"});
    l.argv = {"unshare", "--net", "--fork"};
  }
  l.argv.insert(l.argv.end(), {"/bin/bash", "-c", kOriginalStyleScript, "matrix-run"});
  l.argv.insert(l.argv.end(), run.args.begin(), run.args.end());
  return l;
}

std::string isolationUnavailable() {
  if (std::system("unshare --net --fork true > /dev/null 2>&1") == 0) return "";
  return "network namespaces are not available here (unshare --net needs root or user "
         "namespaces)";
}
