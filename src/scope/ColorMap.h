// uXMS's line colors (users guide 53.4.2, --colormap, --colorany): a report line is drawn in
// the color of the first entry whose pattern appears in its variable name, source or
// community.
#pragma once

#include <string>
#include <vector>

class ColorMap {
 public:
  // "PATTERN, color" as in `colormap = pHelmIvP, red`. False (and nothing added) if the
  // text has no pattern or names no known color.
  bool add(const std::string& spec);
  // Each pattern gets a color not yet used (cycling when all are taken).
  void addAny(const std::string& pattern);
  // The escape code for a line, or "" for none.
  std::string codeFor(const std::string& var, const std::string& source,
                      const std::string& community) const;
  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    std::string pattern;
    std::string color;  // name
  };
  std::vector<Entry> entries_;
};
