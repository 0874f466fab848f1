#include "DistributedAntler.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "MBUtils.h"

namespace {

const char* kFilterTag = "ANTLERFILTER:";

bool inFilter(const std::string& moos_name, const std::vector<std::string>& filter) {
  return filter.empty() || std::find(filter.begin(), filter.end(), moos_name) != filter.end();
}

}  // namespace

std::string antlerClientName(const std::string& drone_name) {
  return "Antler{" + drone_name + "}";
}

std::string thinnedMissionFile(const std::vector<std::string>& filter,
                               const std::vector<std::string>& lines) {
  std::string out = kFilterTag;
  for (const std::string& name : filter) out += name + " ";
  out += "\n";
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

ReceivedMission parseMissionFile(const std::string& value) {
  ReceivedMission mission;
  size_t eol = value.find('\n');
  std::string first = value.substr(0, eol);
  if (!strBegins(first, kFilterTag, false)) {
    mission.text = value;
    return mission;
  }
  std::istringstream names(first.substr(std::string(kFilterTag).size()));
  for (std::string name; names >> name;) mission.filter.push_back(name);
  mission.text = eol == std::string::npos ? "" : value.substr(eol + 1);
  return mission;
}

void growFilter(std::vector<std::string>& filter, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (std::find(filter.begin(), filter.end(), name) == filter.end()) filter.push_back(name);
}

bool primaryLaunches(const AntlerLaunch& launch, bool enable_distributed,
                     const std::vector<std::string>& filter) {
  if (enable_distributed && !launch.run.antler_id.empty()) return false;
  return inFilter(launch.run.moos_name, filter);
}

bool droneLaunches(const AntlerLaunch& launch, bool enable_distributed,
                   const std::string& drone_name, const std::vector<std::string>& filter) {
  if (enable_distributed && !MOOSStrCmp(launch.run.antler_id, drone_name)) return false;
  return inFilter(launch.run.moos_name, filter);
}

std::string runtimeMissionName(const std::tm& local) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "runtime__%d_%d_%d_____%02d_%02d.moos", local.tm_mday,
                local.tm_mon + 1, local.tm_year + 1900, local.tm_hour, local.tm_min);
  return buf;
}

std::string antlerStatus(const std::string& action, const std::string& program,
                         const std::string& drone_name) {
  return "Action=" + action + ",Process=" + program + ",AntlerID=" + drone_name;
}

std::optional<std::string> remoteStatusLine(const std::string& status) {
  std::string action = tokStringParse(status, "Action", ',', '=');
  std::string process = tokStringParse(status, "Process", ',', '=');
  if (action.empty() || process.empty()) return std::nullopt;
  return "   [rmt] Process " + process + " has " + action + " (by " +
         tokStringParse(status, "AntlerID", ',', '=') + ")";
}
