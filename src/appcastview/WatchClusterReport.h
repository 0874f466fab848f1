// The realmcast pane's text for a watch cluster (users guide 46.10.7, figures 150-151):
// with no variable chosen, one row per node and one column per cluster variable, each cell
// the latest value ("-" before any); with one variable chosen, one row per node with that
// variable's Source, Time, Comm and Value. Times count from `start_utc` (the viewer's
// start), or are seconds since 1970 with `utc`.
#pragma once

#include <string>
#include <vector>

#include "RealmCastTree.h"

struct WatchReportOptions {
  bool utc = false;
  double start_utc = 0;
};

std::vector<std::string> watchClusterLines(const RealmCastTree& tree, const WatchCluster& cluster,
                                           const std::string& var, const WatchReportOptions& o);
