// A mission log of our own making, in the layout pLogger writes (AlogFormat), for the tool
// tests that need no file of the original's: a vehicle driving a square at 1 m/s with the
// helm's summaries and a few events, so every tool finds something to report.
#pragma once

#include <cmath>
#include <string>

#include "AlogFormat.h"

// `seconds` of mission at 4 Hz (about 12 lines per step).
inline std::string syntheticAlog(int seconds) {
  std::string log;
  appendAlogHeader(log, {"./MOOSLog_1_1_2026_____00_00_00/MOOSLog_1_1_2026_____00_00_00.alog",
                         17972247333.25286, false});
  appendAlogEntry(log, 0.5, "DB_UPTIME", "MOOSDB_alpha", 2.5, 5);
  appendAlogEntry(log, 0.6, "DEPLOY", "pHelmIvP:HELM_VAR_INIT", "false");
  appendAlogEntry(log, 1.0, "DEPLOY", "uPokeDB", "true");
  appendAlogEntry(log, 1.0, "IVPHELM_LIFE_EVENT", "pHelmIvP",
                  "iter=0,time=1.00, bname=waypt_survey, btype=BHV_Waypoint, event=spawn, "
                  "seed=helm_startup,iter=1");
  double x = 0, y = 0;
  for (int step = 0; step < seconds * 4; ++step) {
    const double t = 1.25 + step * 0.25;
    const double heading = 90.0 * ((step / 80) % 4);
    x += 0.25 * std::sin(heading * M_PI / 180);
    y += 0.25 * std::cos(heading * M_PI / 180);
    appendAlogEntry(log, t, "NAV_X", "uSimMarineV22", x, 5);
    appendAlogEntry(log, t, "NAV_Y", "uSimMarineV22", y, 5);
    appendAlogEntry(log, t, "NAV_SPEED", "uSimMarineV22", 1.0, 5);
    appendAlogEntry(log, t, "NAV_HEADING", "uSimMarineV22", heading, 5);
    appendAlogEntry(log, t + 0.001, "DESIRED_HEADING", "pHelmIvP", heading, 5);
    appendAlogEntry(log, t + 0.001, "DESIRED_SPEED", "pHelmIvP", 1.0, 5);
    appendAlogEntry(log, t + 0.002, "IVPHELM_ITER", "pHelmIvP", step + 1.0, 5);
    appendAlogEntry(log, t + 0.003, "IVPHELM_SUMMARY", "pHelmIvP",
                    "iter=" + std::to_string(step + 1) + ",active_bhvs=waypt_survey$" +
                        std::to_string(step / 80) + "$100.00000$9$0.00000$0/0$1$$");
    appendAlogEntry(log, t + 0.004, "WPT_INDEX",
                    "pHelmIvP:" + std::to_string(step + 1) + ":waypt_survey",
                    static_cast<double>(step / 80), 5);
    appendAlogEntry(log, t + 0.005, "PHELMIVP_ITER_GAP", "pHelmIvP", 1.0 + (step % 7) * 0.05, 5);
    appendAlogEntry(log, t + 0.005, "PHELMIVP_ITER_LEN", "pHelmIvP", 0.01, 5);
    if (step % 40 == 0) {
      appendAlogEntry(log, t + 0.006, "NODE_REPORT_LOCAL", "pNodeReporter",
                      "NAME=alpha,X=" + std::to_string(x) + ",Y=" + std::to_string(y) +
                          ",SPD=1,HDG=" + std::to_string(heading));
    }
  }
  return log;
}
