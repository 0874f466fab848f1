#include "IterGapAnalyzer.h"

#include <algorithm>
#include <ostream>

#include "AlogEntry.h"
#include "AlogNumber.h"
#include "MBUtils.h"
#include "NumberFormat.h"
#include "TextPadding.h"

namespace {

const std::vector<double> kGapThresholds = {1.25, 1.5, 2.0};
const std::vector<double> kLenThresholds = {0.25, 0.5, 0.75, 1.0};
// Column labels as the original prints them.
const std::vector<std::string> kGapLabels = {">1.25", ">1.50", ">2.0"};
const std::vector<std::string> kLenLabels = {">0.25", ">0.50", ">0.75", ">1.0"};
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

void IterGapAnalyzer::printTable(std::ostream& os, const char* what,
                                 const std::map<std::string, Series>& table,
                                 const std::vector<std::string>& labels) {
  size_t width = 10;
  for (const auto& [app, s] : table) width = std::max(width, app.size() + 2);
  os << padRight("", width) << padLeft(what, 8) << padLeft(what, 8);
  for (size_t i = 0; i < labels.size(); ++i) os << padLeft("PCT", 9);
  os << "\n" << padRight("AppName", width) << padLeft("MAX", 8) << padLeft("AVG", 8);
  for (const auto& label : labels) os << padLeft(label, 9);
  os << "\n" << std::string(width + 16 + 9 * labels.size(), '-') << "\n";
  for (const auto& [app, s] : table) {
    os << padRight(app, width) << padLeft(doubleToString(s.max, 2), 8)
       << padLeft(doubleToString(s.sum / static_cast<double>(s.count), 2), 8);
    for (uint64_t n : s.over) {
      os << padLeft(doubleToString(static_cast<double>(n) / static_cast<double>(s.count), 3), 9);
    }
    os << "\n";
  }
}

void IterGapAnalyzer::print(std::ostream& os) const {
  printTable(os, "GAP", gaps_, kGapLabels);
  os << "\n";
  printTable(os, "LEN", lens_, kLenLabels);
  // The collective figures are the mean of the apps' means, so every app weighs the same.
  auto collective = [](const std::map<std::string, Series>& table) {
    double sum = 0;
    for (const auto& [app, s] : table) sum += s.sum / static_cast<double>(s.count);
    return table.empty() ? 0.0 : sum / static_cast<double>(table.size());
  };
  os << "\nMission Summary\n" << std::string(32, '-') << "\n";
  os << "Collective APP_GAP: " << doubleToString(collective(gaps_), 2) << "\n";
  os << "Collective APP_LEN: " << doubleToString(collective(lens_), 2) << "\n";
}
