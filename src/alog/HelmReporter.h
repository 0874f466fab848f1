// aloghelm's logic: from the helm's own postings, the behaviors' life events
// (IVPHELM_LIFE_EVENT), the mode changes (the "modes=" field of IVPHELM_SUMMARY, or
// IVPHELM_MODE) and the behavior-state changes (IVPHELM_BHV_ACTIVE/RUNNING/IDLE/COMPLETED,
// grouped by helm iteration), with chosen variables interleaved in time.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "NamePattern.h"

struct AlogEntry;

enum class HelmReport { Life, Modes, Behaviors };

struct HelmReportOptions {
  HelmReport report = HelmReport::Life;
  bool colors = true;
  std::string watch;            // --watch=BHV: mark the lines where it changed group
  NamePatternList interleaved;  // MOOS variables printed as they occur
};

struct LifeEvent {
  std::string time, iter, event, behavior, type, seed;
};

// Splits an IVPHELM_LIFE_EVENT value; false if it is not one.
bool parseLifeEvent(std::string_view value, LifeEvent& event);

class HelmReporter {
 public:
  HelmReporter(HelmReportOptions options, std::ostream& os);
  void add(const AlogEntry& entry);
  // Flushes pending output and prints the closing lines.
  void finish(uint64_t total_lines);

 private:
  enum Group { Active, Running, Idle, Completed };
  void noteMode(double time, const std::string& mode);
  void flushBehaviors();
  void printInterleaved(const AlogEntry& entry);

  HelmReportOptions options_;
  std::ostream& os_;
  std::vector<LifeEvent> life_;
  // pLogger logs values the DB re-sends, with their old time stamps: these sets of lines
  // seen and the latest iteration time keep such copies out of the report.
  std::set<std::string, std::less<>> seen_life_;
  std::set<std::string, std::less<>> seen_lines_;
  double latest_iteration_time_ = -1e300;
  std::string mode_;
  std::string iteration_;
  // Behavior groups: current and as last printed, with the time of the latest change.
  std::array<std::string, 4> groups_;
  std::array<std::string, 4> printed_;
  bool pending_ = false;
  double pending_time_ = 0;
};
