// pAntler's command-line overloads (essentials.md §3.2): `--MOOSTimeWarp=10` rewrites every
// `MOOSTimeWarp = ...` line of the mission into a copy, `<FILE>++`, which the children get.
#pragma once

#include <string>
#include <utility>
#include <vector>

using MissionOverload = std::pair<std::string, std::string>;  // NAME, VALUE

// The text of the `++` copy: each line whose name (white space removed) equals an
// overload NAME exactly is commented out and followed by `NAME = VALUE`; an empty line is
// appended at the end. A later overload of the same NAME wins.
std::string applyOverloads(const std::string& mission_text,
                           const std::vector<MissionOverload>& overloads);

// The name of the copy written for `mission_path`.
inline std::string overloadedMissionPath(const std::string& mission_path) {
  return mission_path + "++";
}
