// Distributed Antler (essentials.md §3.7): a primary publishes its thinned mission as
// MISSION_FILE under the client name `Antler{}`; headless drones (`Antler{NAME}`) launch the
// Run lines whose AntlerID names them and report each launch and quit as ANTLER_STATUS.
// These are the message formats and the choices both sides make; the apps do the I/O.
#pragma once

#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "AntlerConfig.h"

inline constexpr const char* kMissionFileVar = "MISSION_FILE";
inline constexpr const char* kAntlerStatusVar = "ANTLER_STATUS";

// `Antler{}` for the primary (empty name), `Antler{NAME}` for a drone.
std::string antlerClientName(const std::string& drone_name);

// MISSION_FILE's value: `ANTLERFILTER:` + each filter name followed by a space + newline,
// then each line followed by a newline. `lines` are the mission's valid lines
// (MissionFile::validLines()).
std::string thinnedMissionFile(const std::vector<std::string>& filter,
                               const std::vector<std::string>& lines);

struct ReceivedMission {
  std::vector<std::string> filter;  // names of the ANTLERFILTER: line, in order
  std::string text;                 // the mission without that line
};
// Splits a MISSION_FILE value. The ANTLERFILTER: tag is matched case-insensitively on the
// first line; without it the whole value is the mission.
ReceivedMission parseMissionFile(const std::string& value);

// Adds the names not yet present; a drone's filter only ever grows.
void growFilter(std::vector<std::string>& filter, const std::vector<std::string>& names);

// Whether the primary launches this Run line itself: with EnableDistributed only lines
// without AntlerID; and only names in `filter` unless it is empty (exact comparison).
bool primaryLaunches(const AntlerLaunch& launch, bool enable_distributed,
                     const std::vector<std::string>& filter);
// Whether drone `drone_name` launches it: the lines whose AntlerID equals the name
// (case-insensitively), or every line if the mission does not enable distribution; and
// only names in `filter` unless it is empty.
bool droneLaunches(const AntlerLaunch& launch, bool enable_distributed,
                   const std::string& drone_name, const std::vector<std::string>& filter);

// `runtime_<stamp>.moos`, stamp `_D_M_YYYY_____HH_MM` of `local` (e.g.
// `runtime__5_8_2026_____18_22.moos`).
std::string runtimeMissionName(const std::tm& local);

// ANTLER_STATUS: `Action=<action>,Process=<program>,AntlerID=<drone>`.
std::string antlerStatus(const std::string& action, const std::string& program,
                         const std::string& drone_name);
// The primary's line for a received ANTLER_STATUS:
// `   [rmt] Process <P> has <Action> (by <AntlerID>)`; nothing if it is not one.
std::optional<std::string> remoteStatusLine(const std::string& status);
