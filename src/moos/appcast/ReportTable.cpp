#include "ReportTable.h"

#include <algorithm>

ReportTable::ReportTable(std::vector<std::vector<std::string>> headers)
    : headers_(std::move(headers)) {}

void ReportTable::addRow(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

std::string ReportTable::text() const {
  // The dashes line: under each column, as long as its longest header cell.
  std::vector<std::string> dashes;
  for (const auto& h : headers_)
    for (size_t i = 0; i < h.size(); ++i) {
      if (dashes.size() <= i) dashes.emplace_back();
      if (h[i].size() > dashes[i].size()) dashes[i] = std::string(h[i].size(), '-');
    }
  std::vector<const std::vector<std::string>*> lines;
  for (const auto& h : headers_) lines.push_back(&h);
  lines.push_back(&dashes);
  for (const auto& r : rows_) lines.push_back(&r);

  std::vector<size_t> width;
  for (const auto* line : lines)
    for (size_t i = 0; i < line->size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], (*line)[i].size());
    }
  std::string out;
  for (const auto* line : lines) {
    std::string text;
    for (size_t i = 0; i < line->size(); ++i) {
      text += (*line)[i];
      if (i + 1 < line->size()) text += std::string(width[i] - (*line)[i].size() + 2, ' ');
    }
    text.erase(text.find_last_not_of(' ') + 1);
    out += text + "\n";
  }
  return out;
}
