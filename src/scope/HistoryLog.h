// The recent values of uXMS's history variable (users guide 53.3.2). Successive mail with
// the same source and value is folded into one entry whose count grows, so a long run of
// identical posts takes one line.
#pragma once

#include <cstddef>
#include <deque>
#include <string>

#include "MOOSMsg.h"

class HistoryLog {
 public:
  struct Entry {
    CMOOSMsg msg;  // the latest of the folded posts
    unsigned count = 1;
  };

  explicit HistoryLog(size_t capacity = 100) : capacity_(capacity) {}

  void add(const CMOOSMsg& msg);
  // Oldest first.
  const std::deque<Entry>& entries() const { return entries_; }
  void clear() { entries_.clear(); }

 private:
  size_t capacity_;
  std::deque<Entry> entries_;
};
