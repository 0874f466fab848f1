// One item of uProcessWatch's `watch` / `nowatch` parameters (users guide 50.3.2, 50.3.4): a
// process name, or a prefix ending in `*` (`uXMS*` matches `uXMS_845`), and for `watch` an
// optional variable that reports the process's presence (`pBasicContactMgr : BCM_OK`).
#pragma once

#include <optional>
#include <string>
#include <vector>

struct WatchPattern {
  std::string name;  // without the trailing '*'
  bool prefix = false;
  std::string var;  // presence variable, "" if none

  bool matches(const std::string& proc) const;
};

// Parses a comma-separated list ("pA, pB:PB_OK, uXMS*"); on a bad item returns nothing and
// sets `why` to what was expected. `allow_var` is false for `nowatch`.
std::optional<std::vector<WatchPattern>> parseWatchPatterns(const std::string& value,
                                                            bool allow_var, std::string& why);
