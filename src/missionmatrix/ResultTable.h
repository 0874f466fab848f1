// pMissionMatrix's results (docs/pmissionmatrix.md): one row per run, as CSV (results.csv)
// and as an aligned summary for people (summary.txt and the terminal), with the totals and
// the throughput.
#pragma once

#include <string>
#include <vector>

#include "MatrixPlan.h"
#include "RunOutcome.h"

struct MatrixRow {
  MatrixRun run;
  std::string mission;  // its name
  RunOutcome outcome;
};

class ResultTable {
 public:
  ResultTable(std::vector<std::string> vars, int jobs) : vars_(std::move(vars)), jobs_(jobs) {}
  void add(MatrixRow row);
  const std::vector<MatrixRow>& rows() const { return rows_; }

  // Columns: run, mission, args, rep, status, grade, finish, exit, sim_s, wall_s, the report
  // file's columns (in the order first seen), the result variables, dir.
  std::string csv() const;
  // The same, aligned, then the counts of each status, the total wall time and missions per
  // minute. `elapsed`: real seconds the whole matrix took.
  std::string summary(double elapsed) const;
  // Every run passed (or, with nothing grading it, finished).
  bool allPassed() const;

 private:
  std::vector<std::string> header() const;
  std::vector<std::string> cells(const MatrixRow& row) const;
  std::vector<std::string> reportKeys() const;
  std::vector<std::string> varNames() const;

  std::vector<std::string> vars_;
  int jobs_;
  std::vector<MatrixRow> rows_;
};

// One CSV field, quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text);
