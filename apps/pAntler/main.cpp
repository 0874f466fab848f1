// pAntler: launches a MOOS community from a mission file (see docs/pantler.md).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "AntlerCommandLine.h"
#include "AntlerConfig.h"
#include "Community.h"
#include "Distributed.h"
#include "DistributedAntler.h"
#include "MissionFile.h"
#include "MissionOverloads.h"
#include "ProgramLocator.h"

namespace {

// The original's usage, error and "could not start" exits all use this status.
constexpr int kFailure = 255;

const char* kUsage =
    "Usage:\n"
    "  pAntler MISSION.moos [--MOOSTimeWarp=W] [--NAME=VALUE ...] [--quiet] [--terse]\n"
    "      launch every Run line of the ANTLER block of MISSION.moos\n"
    "  pAntler MISSION.moos \"NAME1 NAME2 ...\"\n"
    "      launch only the Run lines with these MOOS names\n"
    "  pAntler DBHOST DBPORT ANTLERNAME\n"
    "      headless drone of a distributed Antler: waits for the primary's MISSION_FILE\n"
    "--NAME=VALUE replaces every `NAME = ...` line in a copy of the mission, MISSION.moos++,\n"
    "which the launched apps then read.\n";

const char* kBanner =
    "*************************************************************\n"
    "*                                                           *\n"
    "*      This is Antler, head of MOOS, launching a community  *\n"
    "*                                                           *\n"
    "*************************************************************\n";

bool writeOverloadedCopy(const AntlerCommandLine& cl, std::string& copy_path) {
  std::ifstream in(cl.mission_file, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  copy_path = overloadedMissionPath(cl.mission_file);
  std::ofstream out(copy_path, std::ios::binary | std::ios::trunc);
  out << applyOverloads(text.str(), cl.overloads);
  return static_cast<bool>(out.flush());
}

}  // namespace

int main(int argc, char** argv) {
  AntlerCommandLine cl = AntlerCommandLine::parse({argv + 1, argv + argc});
  switch (cl.mode) {
    case AntlerCommandLine::Mode::Error:
      std::cout << cl.error << std::endl;
      return kFailure;
    case AntlerCommandLine::Mode::Usage:
      std::cout << kUsage;
      return kFailure;
    case AntlerCommandLine::Mode::Help:
      std::cout << kUsage;
      return 0;
    case AntlerCommandLine::Mode::Version:
      std::cout << "pAntler " << MOOSIVP_VERSION << " (moosivp, C++ reimplementation)\n";
      return 0;
    case AntlerCommandLine::Mode::Drone:
    case AntlerCommandLine::Mode::Primary:
    case AntlerCommandLine::Mode::Filtered:
      break;
  }

  CommunityOptions options;
  using V = CommunityOptions::Verbosity;
  options.verbosity = cl.quiet ? V::Quiet : (cl.terse ? V::Terse : V::Normal);
  bool chatty = options.verbosity == V::Normal;
  if (chatty) std::cout << kBanner;
  options.own_dir = executableDirectory();
  const char* path = std::getenv("PATH");
  options.path_env = path ? path : "";
  const char* display = std::getenv("DISPLAY");
  options.have_display = display && *display;
  if (cl.mode == AntlerCommandLine::Mode::Drone) return runDrone(cl, std::move(options));

  options.mission_file = cl.mission_file;
  if (cl.needsMissionCopy() && !writeOverloadedCopy(cl, options.mission_file)) {
    std::cout << "error making overloaded mission file" << std::endl;
    return kFailure;
  }
  std::string error;
  std::optional<MissionFile> mission = MissionFile::load(options.mission_file, error);
  if (!mission) {
    std::cout << "error reading mission file" << std::endl;
    std::cerr << "pAntler: " << error << std::endl;
    return kFailure;
  }
  std::optional<AntlerConfig> config = AntlerConfig::fromMission(*mission);
  if (!config) {
    std::cout << "error reading antler config block from mission file" << std::endl;
    return kFailure;
  }
  for (const std::string& p : config->problems) std::cerr << p << std::endl;
  if (chatty && config->executable_path.empty())
    std::cout << "Unless directed otherwise using system path to locate binaries" << std::endl;
  if (chatty) std::cout << "|****** Launch ******|" << std::endl;

  const bool distributed = config->enable_distributed;
  options.select = [distributed, filter = cl.filter](const AntlerLaunch& launch) {
    return primaryLaunches(launch, distributed, filter);
  };
  std::optional<PrimaryLink> link;
  options.on_launching_done = [&link] {
    if (link) link->start();
  };
  Community community(std::move(*config), options);
  if (distributed) link.emplace(community, *mission, cl.filter, options.verbosity);
  const int status = community.run();
  // The link's comms thread posts to the community: close it while the community exists.
  link.reset();
  return status;
}
