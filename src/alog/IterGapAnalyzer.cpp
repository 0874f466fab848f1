#include "IterGapAnalyzer.h"

#include <algorithm>
#include <ostream>

#include "AlogEntry.h"
#include "AlogNumber.h"
#include "MBUtils.h"

namespace {

const std::vector<double> kGapThresholds = {1.25, 1.5, 2.0};
const std::vector<double> kLenThresholds = {0.25, 0.5, 0.75, 1.0};
constexpr std::string_view kGapSuffix = "_ITER_GAP";
constexpr std::string_view kLenSuffix = "_ITER_LEN";

}  // namespace

void IterGapAnalyzer::addSample(Series& s, double value, const std::vector<double>& thresholds) {
  if (s.over.empty()) s.over.assign(thresholds.size(), 0);
  s.max = s.count == 0 ? value : std::max(s.max, value);
  s.sum += value;
  ++s.count;
  for (size_t i = 0; i < thresholds.size(); ++i) {
    if (value > thresholds[i]) ++s.over[i];
  }
}

void IterGapAnalyzer::add(const AlogEntry& entry) {
  const std::string_view var = entry.var;
  if (var.size() <= kGapSuffix.size()) return;
  const std::string_view suffix = var.substr(var.size() - kGapSuffix.size());
  const bool gap = suffix == kGapSuffix;
  if (!gap && suffix != kLenSuffix) return;
  const std::string_view text = trimmedValue(entry);
  double value = 0;
  if (!parseAlogNumber(text, value)) return;
  const std::string app(var.substr(0, var.size() - kGapSuffix.size()));
  if (gap) {
    addSample(gaps_[app], value, kGapThresholds);
  } else {
    addSample(lens_[app], value, kLenThresholds);
  }
}

// The original's table heads and dash line, byte for byte. Its dashes do not match its
// columns (five runs for six columns), so the rows line up under the heads instead: each
// value starts where its head does, at least one blank after the previous one.
struct IterTableLayout {
  const char* heads;
  std::vector<size_t> starts;  // the column of each head
};

namespace {

const IterTableLayout kGapLayout = {
    "             GAP     GAP       PCT     PCT     PCT    \n"
    "AppName      MAX     AVG       >1.25   >1.50   >2.0   \n"
    "------------------   -----      -----   -----   -----  \n",
    {0, 13, 21, 31, 39, 47}};
const IterTableLayout kLenLayout = {
    "             LEN    LEN      PCT     PCT     PCT     PCT  \n"
    "AppName      MAX    AVG      >0.25   >0.50   >0.75   >1.0 \n"
    "------------------  -----     -----   -----   -----   -----\n",
    {0, 13, 20, 29, 37, 45, 53}};

}  // namespace

void IterGapAnalyzer::printTable(std::ostream& os, const IterTableLayout& layout,
                                 const std::map<std::string, Series>& table) {
  os << layout.heads;
  for (const auto& [app, s] : table) {
    const double n = static_cast<double>(s.count);
    std::vector<std::string> cells = {app, doubleToString(s.max, 2), doubleToString(s.sum / n, 2)};
    for (uint64_t over : s.over) cells.push_back(doubleToString(static_cast<double>(over) / n, 3));
    std::string row;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) row.resize(std::max(row.size() + 1, layout.starts[i]), ' ');
      row += cells[i];
    }
    os << row << "\n";
  }
}

void IterGapAnalyzer::print(std::ostream& os) const {
  printTable(os, kGapLayout, gaps_);
  os << "\n";
  printTable(os, kLenLayout, lens_);
  // The collective figures are the mean of the apps' means, so every app weighs the same.
  // Without any app the original divides by zero and prints "-nan".
  auto collective = [](const std::map<std::string, Series>& table) {
    if (table.empty()) return std::string("-nan");
    double sum = 0;
    for (const auto& [app, s] : table) sum += s.sum / static_cast<double>(s.count);
    return doubleToString(sum / static_cast<double>(table.size()), 2);
  };
  // The heading's spelling is the original's.
  os << "\nMission Summmary \n" << std::string(27, '-') << "\n";
  os << " Collective APP_GAP: " << collective(gaps_) << "\n";
  os << " Collective APP_LEN: " << collective(lens_) << "\n\n";
}
