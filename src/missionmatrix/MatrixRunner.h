// Runs a plan (docs/pmissionmatrix.md): at most `jobs` runs at a time, each started by
// runLaunch() in its own folder, stopped (with ktm for the original's style) after the
// timeout or when the matrix is interrupted, and its outcome read as soon as it ends.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "MatrixPlan.h"
#include "ProgressBar.h"
#include "ResultTable.h"

class MatrixRunner {
 public:
  MatrixRunner(std::vector<MatrixMission> missions, MatrixOptions options, std::string bin);

  // Whether original-style runs get a network namespace each (else they run one at a time).
  void setIsolation(bool isolate) { isolate_ = isolate; }
  // Called after every start and every end.
  void onProgress(std::function<void(const MatrixProgress&, const MatrixRow* ended)> fn) {
    progress_ = std::move(fn);
  }
  // Runs every planned run; returns early (stopping those running) once `stop` is set.
  ResultTable run(const std::vector<MatrixRun>& plan, const std::atomic<bool>& stop);

 private:
  std::vector<MatrixMission> missions_;
  MatrixOptions options_;
  std::string bin_;
  bool isolate_ = true;
  std::function<void(const MatrixProgress&, const MatrixRow*)> progress_;
};
