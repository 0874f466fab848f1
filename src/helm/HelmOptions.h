// The helm engine's configuration (the pHelmIvP parameters of guide §5.4 that reach it).
#pragma once

#include <string>
#include <vector>

#include "IvPDomain.h"

struct HelmOptions {
  IvPDomain domain;
  std::string ownship;  // the community name
  bool start_in_drive = false;
  bool allow_park = true;
  bool park_on_allstop = false;
  std::string helm_prefix;  // "FOO" gives FOO_DESIRED_SPEED
  std::vector<std::string> other_override_vars;
  // Apps to see in DB_CLIENTS before the posts behaviors make in onHelmStart() go out.
  std::vector<std::string> hold_on_apps;
  // > 0: a standby helm, taking over after this many seconds without another helm's
  // IVPHELM_STATE heartbeat.
  double standby = -1;
};
