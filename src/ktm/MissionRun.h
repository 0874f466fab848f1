// Which processes belong to the MOOS runs launched from one folder: what ktm stops.
//
// A process belongs if it is the user's own, works in that folder, and
//   - is a pAntler, or descends from such a pAntler (the apps it launched), or
//   - names a mission file (*.moos, *.moos++) among its arguments and is a MOOS program:
//     one of the programs installed beside ktm, or one the mission's ANTLER block runs
//     (so an app whose pAntler died, a uMAC, a uPokeDB count; an editor on the file does
//     not).
// With names, only the processes among those whose program or MOOS name (the argument
// after the mission file, pAntler's alias) is one of them.
#pragma once

#include <sys/types.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "ProcessTable.h"

struct RunScope {
  std::string folder;  // absolute, as /proc shows working folders
  uid_t uid = 0;
  std::set<std::string> moos_programs;  // program names installed beside ktm
  std::set<std::string> names;          // empty: every process of the runs
  // The program names a mission file's ANTLER block runs (path relative to the folder).
  std::function<std::set<std::string>(const std::string& mission)> mission_programs;
};

// The program's name: the last part of its file, else of argv[0].
std::string programName(const ProcessInfo& p);

std::vector<ProcessInfo> processesOfRuns(const std::vector<ProcessInfo>& table,
                                         const RunScope& scope);
