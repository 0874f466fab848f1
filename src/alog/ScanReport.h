// Renders alogscan's tables from an AlogScanner tally, byte for byte as the original.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "AlogScanner.h"

enum class ScanSort { Proc, Vars, Start, Stop, Chars, Lines };

// Parses a --sort value ("start", "stop", "vars", "proc", "chars", "lines").
bool parseScanSort(const std::string& word, ScanSort& sort);

struct ScanReportOptions {
  ScanSort sort = ScanSort::Proc;
  bool reverse = false;
  bool colors = true;
  bool app_stats = false;  // --appstat
  bool rate_only = false;  // --rate_only
};

void printScanReport(std::ostream& os, const AlogScanner& scanner,
                     const ScanReportOptions& options);

// The progress lines the original prints while reading, every 5,000 lines.
class ScanProgress {
 public:
  explicit ScanProgress(std::ostream& os) : os_(os) {}
  void line();
  void finish();

 private:
  std::ostream& os_;
  uint64_t lines_ = 0;
};
