// pSearchGrid (users guide ch. 60): the grid of grid_config (SearchGrid, src/searchgrid),
// counted up by NODE_REPORT / NODE_REPORT_LOCAL positions and reset by PSG_GRID_RESET.
// The whole grid goes out on VIEW_GRID on the first iteration, after each reset and, while
// it changes, at most every kFullGridGap seconds; in between, VIEW_GRID_DELTA carries only
// the cells changed in that iteration.
#pragma once

#include "AppCastingMOOSApp.h"
#include "SearchGrid.h"

class PSearchGrid : public AppCastingMOOSApp {
 public:
  PSearchGrid();
  static constexpr double kFullGridGap = 5;  // MOOS seconds

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void postFullGrid();

  SearchGrid m_search;
  bool m_ready = false;     // the grid was built
  bool m_full_due = true;   // the next iteration posts VIEW_GRID
  bool m_unposted = false;  // changes since the last VIEW_GRID
  double m_full_time = -1;  // MOOS time of the last VIEW_GRID
  unsigned m_resets = 0;
  unsigned m_bad_reports = 0;
};
