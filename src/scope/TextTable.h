// Left-aligned text columns, as the scoping tools print their reports: every column as wide
// as its widest cell, two spaces between columns, no trailing blanks, a dashed rule under
// the header (under the last column only as wide as its header). A row may carry a
// terminal color that wraps the whole line.
#pragma once

#include <string>
#include <vector>

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> headers);

  // Cells beyond the header count are ignored; missing cells are blank.
  void addRow(std::vector<std::string> cells, const std::string& color_code = "");
  size_t rowCount() const { return rows_.size(); }

  // Each line starts with `indent`; with `rule`, a dashed line sits under the header.
  std::string render(const std::string& indent = "", bool rule = true) const;

 private:
  struct Row {
    std::vector<std::string> cells;
    std::string color;
  };
  std::string line(const std::vector<std::string>& cells, const std::vector<size_t>& widths,
                   const std::string& indent) const;
  std::vector<std::string> headers_;
  std::vector<Row> rows_;
};
