// What alogview shows of any logged variable (guide 88.9, 88.12): the VarPlot rows, the
// postings before and after the present time with their node, source and auxiliary source,
// and the LogPlot series of a numeric variable, cut into time buckets (each with its
// minimum and maximum, so a spike shows however many lines a bucket holds).
#pragma once

#include <string>
#include <vector>

#include "AlogFileIndex.h"

struct HistoryRow {
  double time;  // mission time
  std::string node, var, source, aux, value;
};

// Up to `before` rows at or before `t` (oldest first) and up to `after` rows after it.
// `entries` are the variable's lines in `log` (AlogFileIndex::scan or entries); `shift` turns
// log time into mission time.
void historyRows(const AlogFileIndex& log, const std::vector<AlogFileIndex::Entry>& entries,
                 const std::string& node, double shift, double t, size_t before, size_t after,
                 std::vector<HistoryRow>& past, std::vector<HistoryRow>& future);

struct PlotSeries {
  std::vector<double> t, lo, hi;  // per bucket with data: its start (mission time), min, max
  double min = 0, max = 0;
};

// The numeric values of `entries` between t0 and t1 (mission time) in `buckets` buckets.
PlotSeries plotSeries(const AlogFileIndex& log, const std::vector<AlogFileIndex::Entry>& entries,
                      double shift, double t0, double t1, size_t buckets);
