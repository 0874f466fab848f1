// Builds parsed entries from literal lines for the units that take entries one by one.
// The lines are kept alive in a deque, since entries only view them.
#pragma once

#include <deque>
#include <string>

#include "AlogEntry.h"

class EntryMaker {
 public:
  const AlogEntry& operator()(const std::string& line) {
    lines_.push_back(line);
    entries_.emplace_back();
    parseAlogLine(lines_.back(), entries_.back());
    return entries_.back();
  }

 private:
  std::deque<std::string> lines_;
  std::deque<AlogEntry> entries_;
};
