// The appcast requests a viewer posts (users guide 90.2.6, 92.5, 92.8). Three keys, each
// "<viewer>:<purpose>", so an app keeps them apart (AppCastRequests keeps one entry a key):
//   <viewer>:all  discovery, thresh=any: once at start-up to every node and app, and to every
//                 app of a node the first time that node is heard from;
//   <viewer>:app  every node and app, every `kPeriod` real seconds: thresh=run_warning in
//                 the events mode, thresh=any in the streaming mode;
//   <viewer>:sel  the selected app, thresh=any, every period in the events mode.
// The paused mode sends no periodic requests. Each request lasts kDuration real seconds.
//
// Where a request goes: one to the viewer's own community is posted as APPCAST_REQ; one to
// another node N as APPCAST_REQ_<N> (upper case), and one to all nodes as both APPCAST_REQ
// and APPCAST_REQ_ALL, the names uFldShoreBroker bridges to the vehicles as APPCAST_REQ
// (its qbridge / auto_bridge_appcast).
#pragma once

#include <string>
#include <vector>

#include "ScopeSettings.h"

struct RequestPost {
  std::string var;
  std::string value;
  bool operator==(const RequestPost&) const = default;
};

class ViewerRequests {
 public:
  static constexpr double kPeriod = 1.0;    // real seconds between periodic requests
  static constexpr double kDuration = 3.0;  // real seconds each request is honoured

  ViewerRequests(std::string viewer, std::string community);

  std::vector<RequestPost> startUp() const;
  std::vector<RequestPost> newNode(const std::string& node) const;
  // The periodic requests, when `kPeriod` has passed since the last ones (always on the
  // first call); `node`/`app` is the selection ("" when none).
  std::vector<RequestPost> periodic(RefreshMode mode, const std::string& node,
                                    const std::string& app, double now_real);

 private:
  std::vector<RequestPost> to(const std::string& node, const std::string& app,
                              const std::string& purpose, bool any) const;
  std::string viewer_;
  std::string community_;
  double last_periodic_ = -1;
};
