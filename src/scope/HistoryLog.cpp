#include "HistoryLog.h"

namespace {
bool sameValue(const CMOOSMsg& a, const CMOOSMsg& b) {
  if (a.GetType() != b.GetType() || a.GetSource() != b.GetSource()) return false;
  return a.IsDouble() ? a.GetDouble() == b.GetDouble() : a.GetString() == b.GetString();
}
}  // namespace

void HistoryLog::add(const CMOOSMsg& msg) {
  if (!entries_.empty() && sameValue(entries_.back().msg, msg)) {
    entries_.back().msg = msg;
    ++entries_.back().count;
    return;
  }
  entries_.push_back({msg, 1});
  while (entries_.size() > capacity_) entries_.pop_front();
}
