// PSHARE_OUTPUT_SUMMARY read back (essentials.md §5.7): which shares pShare has in place, so a
// broker can tell a request that pShare never saw (pShare started late or restarted) from
// one that took. Entries look like
//   "APPCAST_REQ_ALL->APPCAST_REQ:localhost:9481 & APPCAST_REQ:localhost:9482, X->Y:..."
// with multicast routes as DEST:ADDR:PORT:multicast_N.
#pragma once

#include <set>
#include <string>
#include <tuple>

class PShareOutputSummary {
 public:
  void parse(const std::string& summary);
  // True if every route of the '&'-separated list is in place for src -> dest.
  bool contains(const std::string& src, const std::string& dest, const std::string& routes) const;
  size_t size() const { return shares_.size(); }

 private:
  std::set<std::tuple<std::string, std::string, std::string>> shares_;  // src, dest, route
};
