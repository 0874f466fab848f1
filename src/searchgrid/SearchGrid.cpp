#include "SearchGrid.h"

#include "MBUtils.h"
#include "NodeRecord.h"
#include "XYFormatUtilsConvexGrid.h"

void SearchGrid::addConfig(const std::string& line) {
  const std::string part = stripBlankEnds(line);
  if (!part.empty()) m_config += (m_config.empty() ? "" : ",") + part;
}

bool SearchGrid::build(std::string& error) {
  m_grid = string2ConvexGrid(m_config, &error);
  if (!m_grid.valid()) return false;
  if (m_grid.cellVars().empty()) m_grid.addCellVar("x", 0);
  if (m_grid.get_label().empty()) m_grid.set_label("psg");
  return true;
}

bool SearchGrid::onNodeReport(const std::string& report) {
  auto record = stringToNodeRecord(report);
  if (!record || !record->x || !record->y) return false;
  ++m_reports;
  auto cell = m_grid.cellContaining(*record->x, *record->y);
  if (!cell) {
    ++m_outside;
    return true;
  }
  const double before = m_grid.value(*cell, 0);
  m_grid.addValue(*cell, 0, 1);
  if (m_grid.value(*cell, 0) != before) m_changed.insert(*cell);
  return true;
}

bool SearchGrid::reset(const std::string& var) {
  const std::string name = stripBlankEnds(var);
  if (name.empty()) {
    m_grid.resetAll();
  } else {
    auto ix = m_grid.varIndex(name);
    if (!ix) return false;
    m_grid.resetVar(*ix);
  }
  m_changed.clear();
  return true;
}

std::vector<size_t> SearchGrid::takeChanges() {
  std::vector<size_t> out(m_changed.begin(), m_changed.end());
  m_changed.clear();
  return out;
}
