// The MOOSDB side of distributed Antler (essentials.md §3.7): the primary's link that
// publishes MISSION_FILE and prints the drones' ANTLER_STATUS, and the headless drone.
#pragma once

#include <string>

#include "AntlerCommandLine.h"
#include "Community.h"
#include "MOOSAsyncCommClient.h"
#include "MissionFile.h"

// The primary's connection as `Antler{}`. Constructed before the community runs; start()
// connects (the primary connects only after launching its own Run lines).
class PrimaryLink {
 public:
  PrimaryLink(Community& community, const MissionFile& mission,
              const std::vector<std::string>& filter, CommunityOptions::Verbosity verbosity);
  ~PrimaryLink();
  void start();

 private:
  Community& community_;
  std::string host_;
  int port_ = 9000;
  std::string mission_value_;  // the thinned MISSION_FILE
  bool chatty_;        // the Propagate lines
  bool show_remote_;   // the drones' launch and quit lines (also with --terse)
  MOOSAsyncCommClient client_;
};

// `pAntler DBHOST DBPORT NAME`: runs until a signal. Returns the exit status.
int runDrone(const AntlerCommandLine& cl, CommunityOptions options);
