// A watchcast (users guide 68.6): the latest post of one variable, as pRealm posts it to
// WATCHCAST for a client's watch list. The guide gives no form; ours follows the
// realmcast's: "node=<node>!Q!var=<var>!Q!src=<source>!Q!comm=<community>!Q!time=<t>!Q!
// val=<value>", the time in seconds since 1970 (viewers on several nodes compare them), the
// value as text (a number without trailing zeros).
#pragma once

#include <optional>
#include <string>

struct WatchCast {
  std::string node;
  std::string var;
  std::string source;
  std::string community;
  double time = 0;
  std::string value;

  std::string serialize() const;
  static std::optional<WatchCast> parse(const std::string& text);
  bool operator==(const WatchCast&) const = default;
};
