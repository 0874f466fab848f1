// The logs of one replay (alogview FILE.alog [FILE2.alog ...]), typically one per vehicle,
// on one clock: mission time is seconds since the earliest LOGSTART, so the logs' own times
// (seconds since their own LOGSTART) are shifted by the difference of the starts. Each log
// is indexed in steps (AlogFileIndex); indexSome() advances the one indexed least far, so
// every log is known up to about the same mission time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "AlogFileIndex.h"

class ReplayLogs {
 public:
  // The variables whose lines are indexed one by one: the scene's, the helm's and
  // REGION_INFO.
  static std::vector<std::string> trackedVariables();

  // Opens every file (its header and first lines); false with `why` for the first failure.
  bool open(const std::vector<std::string>& paths, std::string& why);

  size_t size() const { return logs_.size(); }
  AlogFileIndex& log(size_t i) { return *logs_[i]; }
  const AlogFileIndex& log(size_t i) const { return *logs_[i]; }
  // The node name of a log: its MOOSDB's community, else the file name without .alog.
  std::string name(size_t i) const;
  // Add to a log's times to get mission time.
  double shift(size_t i) const { return shifts_[i]; }

  double startTime() const;  // the earliest first entry, mission time
  double endTime() const;    // the latest last entry known so far
  bool indexSome();          // one step; false once everything is indexed
  void indexUntil(double mission_time);
  bool complete() const;
  double progress() const;
  // Every log is indexed at least up to this mission time.
  double indexedTime() const;

 private:
  std::vector<std::unique_ptr<AlogFileIndex>> logs_;
  std::vector<double> shifts_;
};
