// The routes pShare listens on and the names each lets in (essentials.md §5.4-5.6). A point
// input listens on its port whatever host was written (`localhost:9201` hears other
// machines too, as in the original); a multicast input listens on its channel.
#pragma once

#include <string>
#include <vector>

#include "ShareRoute.h"

struct InputRoute {
  ShareRoute route;
  std::vector<std::string> white_list;  // empty: everything

  bool admits(const std::string& name) const;
};

class InputTable {
 public:
  // Adds a listening route; "" or the original's error for a second listener on the same
  // port (or channel).
  std::string add(const ShareRoute& route, const std::vector<std::string>& white_list);

  // The input a frame sent to (ip, port) arrived on; nullptr if none listens there.
  // `local` tells whether `ip` is one of this machine's addresses.
  const InputRoute* find(const std::string& ip, unsigned port, bool local) const;

  // PSHARE_INPUT_SUMMARY: "HOST:PORT" as configured, multicast ones with ":multicast_N",
  // sorted by host then port, joined by "," without spaces.
  std::string summary() const;
  std::string describe() const;  // the "Listening on:" part of the routing table
  const std::vector<InputRoute>& routes() const { return routes_; }

 private:
  std::vector<InputRoute> routes_;
};
