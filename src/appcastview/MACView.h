// What uMAC shows and how it asks for appcasts (users guide 90.3): the content mode (an
// app's appcast, the nodes, the apps of one node, or help), the refresh mode (paused,
// events, streaming: which appcast requests go out), and the selected node and app.
#pragma once

#include <optional>
#include <string>

#include "ScopeSettings.h"  // RefreshMode, shared with uXMS

enum class MACContent { AppCast, Nodes, Procs, Help };

struct MACView {
  MACContent content = MACContent::Nodes;
  RefreshMode refresh = RefreshMode::Events;
  std::string node;  // selected node, "" when none
  std::string app;   // selected app of that node, "" when none
  MACContent before_help = MACContent::Nodes;

  bool hasSelectedApp() const { return !node.empty() && !app.empty(); }
};
