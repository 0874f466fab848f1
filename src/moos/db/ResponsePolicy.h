// The `--response=[client_pattern:]ms,...` setting: how long each client is asked to wait
// between its packets (the TIMING echo's dval2, spec §6.2 and §7.9).
#pragma once

#include <string>
#include <vector>

namespace moos::db {

class ResponsePolicy {
 public:
  // Parses the option value; returns false and sets `error` on a malformed entry.
  bool parse(const std::string& spec, std::string& error);
  // Seconds for `client`: the first matching entry, entries with wildcards tried first as
  // the original does; 0 when none matches.
  double secondsFor(const std::string& client) const;

 private:
  struct Entry {
    std::string pattern;
    double seconds;
  };
  std::vector<Entry> entries_;
};

}  // namespace moos::db
