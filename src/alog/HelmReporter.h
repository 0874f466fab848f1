// aloghelm's logic, as the original aloghelm (24.8) reports: the behaviors' life events
// (IVPHELM_LIFE_EVENT), and from IVPHELM_SUMMARY the helm mode changes ("modes=") and the
// behavior state changes (the names in active_bhvs, running_bhvs, idle_bhvs,
// disabled_bhvs and completed_bhvs), with chosen variables' lines interleaved as they occur.
// The summary is posted as changes only, so each field keeps its last value.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "NamePattern.h"

struct AlogEntry;

struct HelmReportOptions {
  bool life = false;       // -l: the life events table
  bool modes = false;      // -m: mode changes
  bool behaviors = false;  // -b: behavior state changes
  bool colors = true;
  bool truncate = true;         // interleaved lines cut at 80 characters (off: --notrunc)
  std::string watch;            // --watch=BHV: mark the lines where it entered a group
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
  // The closing lines; `total_lines` is what the original counts (one more than the lines).
  void finish(uint64_t total_lines);

 private:
  enum Group { Active, Running, Idle, Disabled, Completed, kGroups };
  void noteSummary(const AlogEntry& entry);
  void printBehaviors(const AlogEntry& entry, const std::string& iter);
  void printLifeTable();

  HelmReportOptions options_;
  std::ostream& os_;
  uint64_t life_posts_ = 0;
  std::vector<LifeEvent> life_;  // distinct events, in the order first seen
  std::set<std::string, std::less<>> seen_life_;
  std::string mode_;
  // Behavior names per group as last posted, and as last printed.
  std::array<std::string, kGroups> groups_;
  std::array<std::string, kGroups> printed_;
};
