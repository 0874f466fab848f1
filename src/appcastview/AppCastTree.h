// What an appcast viewer knows (users guide 90.2.1, 90.3.1): the nodes (MOOS communities)
// heard from, in the order first heard; under each, its apps in the order first heard; for
// each app its latest appcast and how many appcasts came from it. A node's counts are the
// sums over its apps: appcasts received, and the configuration and run warnings of each
// app's latest appcast.
#pragma once

#include <string>
#include <vector>

#include "AppCast.h"

class AppCastTree {
 public:
  struct App {
    std::string name;
    AppCast latest;
    unsigned received = 0;
    unsigned configWarnings() const {
      return static_cast<unsigned>(latest.getConfigWarningCount());
    }
    unsigned runWarnings() const { return latest.getRunWarningCount(); }
  };
  struct Node {
    std::string name;
    std::vector<App> apps;
    unsigned received() const;
    unsigned configWarnings() const;
    unsigned runWarnings() const;
  };
  enum class Added { Update, NewApp, NewNode };

  // Files an appcast under its node and app (names as the appcast gives them; an appcast
  // without both is ignored and reported as an update).
  Added add(const AppCast& cast);

  const std::vector<Node>& nodes() const { return nodes_; }
  const Node* node(const std::string& name) const;
  const App* app(const std::string& node, const std::string& app) const;
  unsigned received() const { return received_; }  // over all nodes

 private:
  std::vector<Node> nodes_;
  unsigned received_ = 0;
};
