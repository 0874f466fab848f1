// A realmcast (users guide 68.4): a multi-line report pRealm posts as REALMCAST, serialised
// as "node=<node>!Q!proc=<proc>!Q!count=<n>!Q!line!Z!line!Z!...": three fields, then the
// report's lines joined by "!Z!".
#pragma once

#include <optional>
#include <string>
#include <vector>

struct RealmCast {
  // The separators of a realmcast's text, which the watchcast shares (WatchCast.h).
  static constexpr const char* kFieldSep = "!Q!";
  static constexpr const char* kLineSep = "!Z!";

  std::string node;
  std::string proc;  // the channel: an app, or MOOSDB_<community>
  unsigned count = 0;
  std::vector<std::string> lines;

  std::string serialize() const;
  // Nothing unless the three fields come first, in order.
  static std::optional<RealmCast> parse(const std::string& text);
  bool operator==(const RealmCast&) const = default;
};
