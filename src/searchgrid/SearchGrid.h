// pSearchGrid's track history (users guide 60.2): the grid built from the grid_config lines
// (joined with commas, as the guide says, and read by string2ConvexGrid), and one count
// added to the first cell variable of the cell holding the vehicle's position in each node
// report, so with steady reports a cell's value grows with the time spent in it.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "XYConvexGrid.h"

class SearchGrid {
 public:
  void addConfig(const std::string& line);
  // Builds the grid from the lines given; false with `error` if they do not make one. A
  // grid without cell_vars gets `x:0`; without a label, "psg".
  bool build(std::string& error);
  const XYConvexGrid& grid() const { return m_grid; }
  const std::string& configText() const { return m_config; }

  // A NODE_REPORT or NODE_REPORT_LOCAL (key=value or JSON form). False if it has no x/y.
  bool onNodeReport(const std::string& report);
  // PSG_GRID_RESET: "" resets every cell variable, a name just that one; false (nothing
  // done) for an unknown name.
  bool reset(const std::string& var);

  // The cells changed since the last call, in index order.
  std::vector<size_t> takeChanges();
  unsigned reports() const { return m_reports; }
  unsigned reportsOutside() const { return m_outside; }

 private:
  std::string m_config;
  XYConvexGrid m_grid;
  std::set<size_t> m_changed;
  unsigned m_reports = 0;
  unsigned m_outside = 0;
};
