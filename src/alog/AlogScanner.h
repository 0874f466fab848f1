// alogscan's tally: per variable the lines, value characters, first/last time and the
// sources that posted it, gathered in one pass with memory in the number of variables.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "AlogEntry.h"

struct VarScanStats {
  std::string var;
  uint64_t lines = 0;
  uint64_t chars = 0;
  double start = 0;
  double stop = 0;
  std::vector<std::string> sources;  // distinct, in first-seen order
};

struct ScanOptions {
  bool no_aux = false;  // --noaux: sources reduced to the app name
};

class AlogScanner {
 public:
  explicit AlogScanner(ScanOptions options = {}) : options_(options) {}

  void add(const AlogEntry& entry);
  const std::vector<VarScanStats>& vars() const { return vars_; }
  // Source as listed: the helm's iteration number is dropped ("pHelmIvP:12:bhv" ->
  // "pHelmIvP:bhv") so one behavior is one source; --noaux keeps only the app.
  std::string_view listedSource(std::string_view src, std::string& scratch) const;

 private:
  ScanOptions options_;
  std::vector<VarScanStats> vars_;
  std::unordered_map<std::string, size_t> index_;
  std::string key_;      // reused lookup key: no allocation per line
  std::string scratch_;  // reused source buffer
};
