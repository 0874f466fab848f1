// The helm of one log through time, for alogview's helm pane: at any mission time, the
// summary as it stood (the journal of IVPHELM_SUMMARY posts applied up to then), the helm
// state, its domain and mode set, and the behavior warnings, errors, life events and mode
// changes so far, with the totals for the whole log (the guide's "(a/b)"). Summaries are
// read back from the log; every kSnapshotEvery of them the accumulated fields are kept, so
// the state at any time costs at most that many lines.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "AlogFileIndex.h"
#include "HelmSummaryState.h"

class HelmTimeline {
 public:
  static constexpr size_t kSnapshotEvery = 128;
  static const std::vector<std::string>& variables();

  struct Event {
    double t;  // the log's time
    std::string text;
  };
  struct State {
    HelmSummaryState summary;
    std::string helm_state;  // IVPHELM_STATE
    std::string domain, modeset;
    double summary_time = -1;  // of the latest summary applied
  };

  explicit HelmTimeline(const AlogFileIndex& log) : log_(log) {}

  bool hasHelm() const;
  // The state at the log's time `t`.
  State stateAt(double t);
  // The last `max` values of a variable (BHV_WARNING, BHV_ERROR, IVPHELM_LIFE_EVENT) up to
  // `t`, most recent first, and how many there are up to t and in the whole log.
  std::vector<Event> recent(const std::string& var, double t, size_t max, size_t* upto = nullptr,
                            size_t* total = nullptr) const;
  // Mode changes up to `t` ("modes=" of the summaries), most recent first.
  std::vector<Event> modeHistory(double t, size_t max);

 private:
  std::string valueAt(uint64_t off) const;
  void extendSnapshots(size_t upto);
  std::string latest(const std::string& var, double t) const;

  const AlogFileIndex& log_;
  // snapshots_[k]: the fields after the first k * kSnapshotEvery summaries.
  std::vector<HelmSummaryState> snapshots_;
  HelmSummaryState building_;
  size_t applied_ = 0;  // summaries applied to building_
  std::vector<Event> mode_changes_;
};
