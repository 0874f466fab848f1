#include "MissionRun.h"

#include <map>

#include "MBUtils.h"

namespace {

std::string lastPart(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool isMission(const std::string& arg) {
  return !strBegins(arg, "-") && (strEnds(arg, ".moos") || strEnds(arg, ".moos++"));
}

// The first mission file argument's index, or 0.
size_t missionIndex(const ProcessInfo& p) {
  for (size_t i = 1; i < p.argv.size(); ++i)
    if (isMission(p.argv[i])) return i;
  return 0;
}

bool isAntler(const ProcessInfo& p) { return programName(p) == "pAntler"; }

bool namedIn(const ProcessInfo& p, const std::set<std::string>& names) {
  if (names.count(programName(p)) || (!p.argv.empty() && names.count(lastPart(p.argv[0]))))
    return true;
  const size_t m = missionIndex(p);
  return m > 0 && m + 1 < p.argv.size() && names.count(p.argv[m + 1]);
}

}  // namespace

std::string programName(const ProcessInfo& p) {
  if (!p.exe.empty()) return lastPart(p.exe);
  return p.argv.empty() ? "" : lastPart(p.argv[0]);
}

std::vector<ProcessInfo> processesOfRuns(const std::vector<ProcessInfo>& table,
                                         const RunScope& scope) {
  std::map<pid_t, const ProcessInfo*> by_pid;
  for (const ProcessInfo& p : table) by_pid[p.pid] = &p;
  auto mine = [&](const ProcessInfo& p) {
    return p.uid == scope.uid && p.cwd == scope.folder && p.state != 'Z';
  };
  auto underAntler = [&](const ProcessInfo& p) {
    // Bounded, so a table read while processes come and go cannot loop.
    const ProcessInfo* q = &p;
    for (int depth = 0; q && depth < 64; ++depth) {
      if (mine(*q) && isAntler(*q)) return true;
      auto up = by_pid.find(q->ppid);
      q = up == by_pid.end() ? nullptr : up->second;
    }
    return false;
  };
  auto moosProgram = [&](const ProcessInfo& p) {
    const size_t m = missionIndex(p);
    if (m == 0) return false;
    const std::string name = programName(p);
    if (scope.moos_programs.count(name) ||
        (!p.argv.empty() && scope.moos_programs.count(lastPart(p.argv[0]))))
      return true;
    return scope.mission_programs && scope.mission_programs(p.argv[m]).count(name) > 0;
  };
  std::vector<ProcessInfo> out;
  for (const ProcessInfo& p : table) {
    if (!mine(p) || !(underAntler(p) || moosProgram(p))) continue;
    if (!scope.names.empty() && !namedIn(p, scope.names)) continue;
    out.push_back(p);
  }
  return out;
}
