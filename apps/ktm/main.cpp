// ktm: stop the MOOS runs launched from a folder (the current one by default) — their
// pAntlers and apps, the user's own only, never anyone else's work (docs/ktm.md).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "AntlerConfig.h"
#include "MBUtils.h"
#include "MissionFile.h"
#include "MissionRun.h"
#include "RunStopper.h"

namespace fs = std::filesystem;

namespace {

void help(std::ostream& out) {
  out << "Usage: ktm [OPTIONS] [NAME ...]\n\n"
      << "Stops the MOOS runs launched from this folder: every pAntler working here and the\n"
      << "apps it launched, and MOOS programs here that name a mission file (an app whose\n"
      << "pAntler died, a uMAC). Only your own processes, only in this folder. With NAMEs,\n"
      << "only the processes of those programs or MOOS names.\n\n"
      << "Options:\n"
      << "  --dir=<folder>   The runs of that folder instead of this one\n"
      << "  --dry-run, -n    List what would be stopped, stop nothing\n"
      << "  --grace=<secs>   Seconds between SIGTERM and SIGKILL (default 10)\n"
      << "  --help, -h       This help\n"
      << "  --version, -v    The release\n";
}

// The programs installed beside ktm: this build's (or installation's) MOOS programs.
std::set<std::string> programsBesideMe() {
  std::set<std::string> names;
  std::error_code ec;
  const fs::path me = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return names;
  for (const fs::directory_entry& e : fs::directory_iterator(me.parent_path(), ec))
    if (e.is_regular_file() && ::access(e.path().c_str(), X_OK) == 0)
      names.insert(e.path().filename().string());
  return names;
}

std::set<std::string> runLinePrograms(const fs::path& folder, const std::string& mission) {
  std::set<std::string> names;
  std::string error;
  auto file = MissionFile::load((folder / mission).string(), error);
  if (!file) return names;
  if (auto antler = AntlerConfig::fromMission(*file))
    for (const AntlerLaunch& l : antler->launches)
      names.insert(fs::path(l.run.program).filename().string());
  return names;
}

std::string describe(const ProcessInfo& p) {
  return programName(p) + "(" + std::to_string(p.pid) + ")";
}

}  // namespace

int main(int argc, char* argv[]) {
  fs::path folder = fs::current_path();
  bool dry = false;
  double grace = 10;
  std::set<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") return help(std::cout), 0;
    if (arg == "-v" || arg == "--version")
      return std::cout << "ktm (moosivp) " << MOOSIVP_VERSION << "\n", 0;
    if (arg == "-n" || arg == "--dry-run") {
      dry = true;
    } else if (strBegins(arg, "--dir=")) {
      folder = arg.substr(6);
    } else if (strBegins(arg, "--grace=")) {
      if (!setDoubleOnString(grace, arg.substr(8)) || grace < 0) {
        std::cerr << "ktm: bad " << arg << "\n";
        return 1;
      }
    } else if (strBegins(arg, "-")) {
      std::cerr << "ktm: unknown option " << arg << " (see --help)\n";
      return 1;
    } else {
      names.insert(arg);
    }
  }
  std::error_code ec;
  folder = fs::canonical(folder, ec);
  if (ec) {
    std::cerr << "ktm: no such folder: " << folder.string() << "\n";
    return 1;
  }

  RunScope scope;
  scope.folder = folder.string();
  scope.uid = ::getuid();
  scope.moos_programs = programsBesideMe();
  scope.names = names;
  std::map<std::string, std::set<std::string>> cache;
  scope.mission_programs = [&](const std::string& mission) {
    auto it = cache.find(mission);
    if (it == cache.end()) it = cache.emplace(mission, runLinePrograms(folder, mission)).first;
    return it->second;
  };
  const std::vector<ProcessInfo> targets = processesOfRuns(readProcessTable(), scope);
  if (targets.empty()) {
    std::cout << "ktm: no MOOS processes of yours in " << scope.folder << "\n";
    return 0;
  }
  std::cout << "ktm: " << (dry ? "would stop" : "stopping") << " " << targets.size()
            << " process(es) in " << scope.folder << ":";
  for (const ProcessInfo& p : targets) std::cout << " " << describe(p);
  std::cout << "\n" << std::flush;
  if (dry) return 0;
  const std::vector<pid_t> left = stopRuns(targets, grace, systemStopHooks());
  if (left.empty()) return 0;
  std::cerr << "ktm: still running:";
  for (pid_t p : left) std::cerr << " " << p;
  std::cerr << "\n";
  return 1;
}
