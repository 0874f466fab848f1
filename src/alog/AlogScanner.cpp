#include "AlogScanner.h"

#include <algorithm>

namespace {

bool allDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::string_view AlogScanner::listedSource(std::string_view src, std::string& scratch) const {
  const size_t c1 = src.find(':');
  if (c1 == std::string_view::npos) return src;
  if (options_.no_aux) return src.substr(0, c1);
  const size_t c2 = src.find(':', c1 + 1);
  if (c2 == std::string_view::npos || !allDigits(src.substr(c1 + 1, c2 - c1 - 1))) return src;
  scratch.assign(src.substr(0, c1 + 1));
  scratch.append(src.substr(c2 + 1));
  return scratch;
}

void AlogScanner::add(const AlogEntry& entry) {
  // Entries stamped before the log's start, and lines without a value, are no postings to
  // the original scanner.
  if (hasNegativeTime(entry) || entry.value.empty()) return;

  key_.assign(entry.var);
  auto [it, inserted] = index_.try_emplace(key_, vars_.size());
  if (inserted) {
    vars_.emplace_back();
    vars_.back().var = key_;
    vars_.back().start = vars_.back().stop = entry.timestamp;
  }
  VarScanStats& v = vars_[it->second];
  const std::string_view src = listedSource(entry.src, scratch_);
  ++v.lines;
  // "Chars" is what the original measures: variable, listed source and raw value.
  v.chars += entry.var.size() + src.size() + entry.value.size();
  v.start = std::min(v.start, entry.timestamp);
  v.stop = std::max(v.stop, entry.timestamp);
  if (std::find(v.sources.begin(), v.sources.end(), src) == v.sources.end()) {
    v.sources.emplace_back(src);
  }
}
