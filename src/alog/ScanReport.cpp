#include "ScanReport.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <string_view>

#include "MBUtils.h"
#include "NumberFormat.h"
#include "TextPadding.h"

namespace {

constexpr std::string_view kReset = "\033[0m";
// The few terminal colors the original cycles through before falling back to default.
constexpr std::string_view kPalette[] = {"\033[31m", "\033[34m", "\033[35m",
                                         "\033[36m", "\033[32m", "\033[33m"};

std::string joinSources(const VarScanStats& v) {
  std::string out;
  for (const auto& s : v.sources) {
    if (!out.empty()) out.push_back(',');
    out += s;
  }
  return out;
}

std::vector<const VarScanStats*> sortedVars(const AlogScanner& scanner,
                                            const ScanReportOptions& o) {
  // The rows start in the order the variables first appear in the log: equal keys keep it.
  std::vector<const VarScanStats*> rows;
  for (const auto& v : scanner.vars()) rows.push_back(&v);
  // Numbers sort stably, descending when reversed; names sort, then the list is reversed.
  auto by_number = [&](auto key) {
    std::stable_sort(rows.begin(), rows.end(), [&](const VarScanStats* a, const VarScanStats* b) {
      return o.reverse ? key(a) > key(b) : key(a) < key(b);
    });
  };
  auto by_name = [&](auto key) {
    std::stable_sort(rows.begin(), rows.end(),
                     [&](const VarScanStats* a, const VarScanStats* b) { return key(a) < key(b); });
    if (o.reverse) std::reverse(rows.begin(), rows.end());
  };
  switch (o.sort) {
    case ScanSort::Proc:
      // Grouping by process orders by first source then name, compared as one string.
      by_name([](const VarScanStats* v) { return v->sources.front() + v->var; });
      break;
    case ScanSort::Vars:
      by_name([](const VarScanStats* v) { return v->var; });
      break;
    case ScanSort::Start:
      by_number([](const VarScanStats* v) { return v->start; });
      break;
    case ScanSort::Stop:
      by_number([](const VarScanStats* v) { return v->stop; });
      break;
    case ScanSort::Chars:
      by_number([](const VarScanStats* v) { return v->chars; });
      break;
    case ScanSort::Lines:
      by_number([](const VarScanStats* v) { return v->lines; });
      break;
  }
  return rows;
}

void printAppStats(std::ostream& os, const AlogScanner& scanner, uint64_t total_lines,
                   uint64_t total_chars) {
  // A variable's totals count once for every source that posted it.
  std::map<std::string, std::pair<uint64_t, uint64_t>> apps;
  for (const auto& v : scanner.vars()) {
    for (const auto& s : v.sources) {
      apps[s].first += v.lines;
      apps[s].second += v.chars;
    }
  }
  os << "\n\n\n";
  os << "MOOS Application              Total Lines  Total Chars  Lines/Total  Chars/Total\n";
  os << "---------------               -----------  -----------  -----------  -----------\n";
  for (const auto& [app, tally] : apps) {
    os << padRight(app, 30) << padLeft(std::to_string(tally.first), 11)
       << padLeft(withCommas(tally.second), 13) << padLeft(percentOf(tally.first, total_lines), 13)
       << padLeft(percentOf(tally.second, total_chars), 13) << "\n";
  }
}

}  // namespace

bool parseScanSort(const std::string& word, ScanSort& sort) {
  static const std::map<std::string, ScanSort> kSorts = {
      {"proc", ScanSort::Proc}, {"vars", ScanSort::Vars},   {"start", ScanSort::Start},
      {"stop", ScanSort::Stop}, {"chars", ScanSort::Chars}, {"lines", ScanSort::Lines}};
  auto it = kSorts.find(word);
  if (it == kSorts.end()) return false;
  sort = it->second;
  return true;
}

void printScanReport(std::ostream& os, const AlogScanner& scanner, const ScanReportOptions& o) {
  uint64_t total_lines = 0, total_chars = 0;
  double start = 0, stop = 0;
  size_t name_width = 13;  // "Variable Name"
  for (size_t i = 0; i < scanner.vars().size(); ++i) {
    const VarScanStats& v = scanner.vars()[i];
    total_lines += v.lines;
    total_chars += v.chars;
    start = i == 0 ? v.start : std::min(start, v.start);
    stop = i == 0 ? v.stop : std::max(stop, v.stop);
    name_width = std::max(name_width, v.var.size());
  }
  const double span = stop - start;
  const double rate = span > 0 ? static_cast<double>(total_chars) / span : 0;
  const std::string rate_line = "Data Rate (chars/sec): " + doubleToString(rate, 2) + "  (" +
                                doubleToString(rate / 1000, 2) + "K/sec)\n";
  if (o.rate_only) {
    os << rate_line;
    return;
  }

  os << padRight("Variable Name", name_width) << " Lines      Chars   Start    Stop  Sources\n";
  os << padRight("-------------", name_width) << " -----      -----  ------  ------  -------\n";
  std::map<std::string, std::string_view> app_colors;
  for (const VarScanStats* v : sortedVars(scanner, o)) {
    if (o.colors) {
      std::string app = v->sources.front().substr(0, v->sources.front().find(':'));
      auto [it, fresh] = app_colors.try_emplace(app, kReset);
      if (fresh && app_colors.size() <= std::size(kPalette))
        it->second = kPalette[app_colors.size() - 1];
      os << it->second;
    }
    os << padRight(v->var, name_width) << padLeft(std::to_string(v->lines), 6)
       << padLeft(withCommas(v->chars), 11) << padLeft(doubleToString(v->start, 2), 8)
       << padLeft(doubleToString(v->stop, 2), 8) << "  " << joinSources(*v) << "\n";
    if (o.colors) os << kReset;
  }
  os << "--------------------------------------------------\n";
  os << "Total variables: " << scanner.vars().size() << "\n";
  os << "Start/Stop Time: " << doubleToString(start, 2) << " / " << doubleToString(stop, 2) << "\n";
  if (o.app_stats) printAppStats(os, scanner, total_lines, total_chars);
  os << rate_line;
}

void ScanProgress::line() {
  ++lines_;
  if (lines_ % 5000 == 0) os_ << "  Lines Read: " << withCommas(lines_) << "\r" << std::flush;
}

void ScanProgress::finish() {
  // The original counts one more read than there are lines (the read that hits the end).
  os_ << "\033[34m  Lines Read: " << withCommas(lines_ + 1) << "\n" << kReset << "\n";
}
