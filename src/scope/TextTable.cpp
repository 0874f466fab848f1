#include "TextTable.h"

#include <algorithm>

#include "TerminalColor.h"

TextTable::TextTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}

void TextTable::addRow(std::vector<std::string> cells, const std::string& color_code) {
  cells.resize(headers_.size());
  rows_.push_back({std::move(cells), color_code});
}

std::string TextTable::line(const std::vector<std::string>& cells,
                            const std::vector<size_t>& widths, const std::string& indent) const {
  std::string out = indent;
  for (size_t i = 0; i < cells.size(); ++i) {
    out += cells[i];
    if (i + 1 < cells.size()) out += std::string(widths[i] - cells[i].size() + 2, ' ');
  }
  out.erase(out.find_last_not_of(' ') + 1);
  return out;
}

std::string TextTable::render(const std::string& indent, bool rule) const {
  std::vector<size_t> widths(headers_.size());
  for (size_t i = 0; i < headers_.size(); ++i) {
    widths[i] = headers_[i].size();
    for (const Row& r : rows_) widths[i] = std::max(widths[i], r.cells[i].size());
  }
  std::string out = line(headers_, widths, indent) + "\n";
  if (rule) {
    std::vector<std::string> dashes;
    // The last column's rule is as wide as its header: values there may be very long.
    for (size_t i = 0; i < widths.size(); ++i)
      dashes.emplace_back(i + 1 < widths.size() ? widths[i] : headers_[i].size(), '-');
    out += line(dashes, widths, indent) + "\n";
  }
  for (const Row& r : rows_) {
    std::string text = line(r.cells, widths, indent);
    out += r.color.empty() ? text : r.color + text + kColorReset;
    out += "\n";
  }
  return out;
}
