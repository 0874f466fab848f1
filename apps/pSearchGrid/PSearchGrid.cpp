#include "PSearchGrid.h"

#include <algorithm>

#include "MBUtils.h"

PSearchGrid::PSearchGrid() {
  SetAppSynopsis(
      "pSearchGrid keeps a grid of square cells over a convex polygon and counts, cell by cell, "
      "the node reports of vehicles inside it, posting the grid on VIEW_GRID for viewers.");
  Params().add(
      "grid_config", "pts={..}|cell_size=N|cell_vars=v:init|cell_min=v:N|cell_max=v:N|label=L",
      "none", "a part of the grid description; the lines are joined with commas",
      [this](const std::string& v, std::string&) {
        m_search.addConfig(v);
        return true;
      },
      true);
  Interface()
      .subscribes("NODE_REPORT", "vehicle positions")
      .subscribes("NODE_REPORT_LOCAL", "the own vehicle's position")
      .subscribes("PSG_GRID_RESET", "\"\" resets every cell variable, a name just that one")
      .publishes("VIEW_GRID", "the whole grid (XYConvexGrid spec)")
      .publishes("VIEW_GRID_DELTA", "label=L,cell=ix:var:val,...: the cells just changed");
}

bool PSearchGrid::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  std::string error;
  m_ready = m_search.build(error);
  if (!m_ready) reportConfigWarning("no grid from grid_config: " + error);
  registerVariables();
  return true;
}

bool PSearchGrid::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PSearchGrid::registerVariables() {
  for (const char* var : {"NODE_REPORT", "NODE_REPORT_LOCAL", "PSG_GRID_RESET"}) Register(var, 0);
}

bool PSearchGrid::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  if (!m_ready) return true;
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "NODE_REPORT" || key == "NODE_REPORT_LOCAL") {
      if (!m_search.onNodeReport(msg.GetString())) ++m_bad_reports;
    } else if (key == "PSG_GRID_RESET") {
      if (m_search.reset(msg.GetString())) {
        ++m_resets;
        m_full_due = true;
        reportEvent("Grid reset: " + (msg.GetString().empty() ? "all" : msg.GetString()));
      } else {
        reportEvent("PSG_GRID_RESET=" + msg.GetString() + " ignored: no such cell variable");
      }
    }
  }
  return true;
}

bool PSearchGrid::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_ready) {
    const std::vector<size_t> changed = m_search.takeChanges();
    if (!changed.empty()) m_unposted = true;
    const bool full_gap = m_full_time < 0 || m_curr_time - m_full_time >= kFullGridGap;
    if (m_full_due || (m_unposted && full_gap))
      postFullGrid();
    else if (!changed.empty())
      Notify("VIEW_GRID_DELTA", m_search.grid().get_spec_cells(changed));
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

void PSearchGrid::postFullGrid() {
  Notify("VIEW_GRID", m_search.grid().get_spec());
  m_full_due = false;
  m_unposted = false;
  m_full_time = m_curr_time;
}

bool PSearchGrid::buildReport() {
  if (!m_ready) {
    m_msgs << "No grid: see the configuration warnings.\n";
    return true;
  }
  const XYConvexGrid& grid = m_search.grid();
  size_t visited = 0;
  double max_value = 0;
  for (size_t ix = 0; ix < grid.size(); ++ix) {
    const double v = grid.value(ix, 0);
    if (v != grid.cellVars()[0].init) ++visited;
    max_value = ix == 0 ? v : std::max(max_value, v);
  }
  std::string vars;
  for (const GridCellVar& v : grid.cellVars())
    vars += (vars.empty() ? "" : ",") + v.name + ":" + doubleToStringX(v.init, 6);
  m_msgs << "Grid label:     " << grid.get_label() << "\n"
         << "Cells:          " << grid.size() << " (cell size "
         << doubleToStringX(grid.cellSize(), 6) << ")\n"
         << "Cell vars:      " << vars << "\n\n"
         << "Node reports:   " << m_search.reports()
         << " (outside the grid: " << m_search.reportsOutside() << ", unreadable: " << m_bad_reports
         << ")\n"
         << "Cells visited:  " << visited << "\n"
         << "Highest " << grid.cellVars()[0].name << ":      " << doubleToStringX(max_value, 6)
         << "\n"
         << "Resets:         " << m_resets << "\n";
  return true;
}
