// Two runs of one mission side by side (typically ours against the original's reference
// log): lined up on an alignment event, their mission events are matched variable by
// variable, and the differences beyond the given tolerances are listed: events one run has
// and the other lacks, events in a different order, events at different mission times,
// paths apart, variables only one run posted.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "MissionEvents.h"
#include "NamePattern.h"
#include "RunLog.h"
#include "TrackDeviation.h"
#include "ValueTolerance.h"

// VAR=VALUE: the first post of VAR with that exact value.
struct EventSpec {
  std::string var;
  std::string value;
  bool parse(const std::string& text);  // false without '=' or a variable
  std::string text() const { return var + "=" + value; }
};

struct CompareOptions {
  std::vector<std::string> event_vars;  // whose changes are the mission events (NAV_* form)
  EventSpec align{"DEPLOY", "true"};    // time 0 of both runs
  std::optional<EventSpec> end;         // the window closes here (else at the log's end)
  double end_margin = 1;                // s after the end event still in the window
  double time_abs = 2;                  // s: an event's time may differ by this...
  double time_pct = 3;                  // ... or by this % of its mission time
  double order_slack = 0.5;             // s: events closer than this may swap
  ValueTolerance value_tol;             // numbers inside event values
  std::map<std::string, ValueTolerance> var_value_tol;  // per variable, instead
  bool track = true;
  std::string track_x = "NAV_X", track_y = "NAV_Y";
  double track_tol = 5;               // m: the paths' largest distance
  std::vector<std::string> presence;  // variables (NAV_* form) both runs must have posted

  // Every variable the comparison reads, for RunLog::read.
  NamePatternList wanted() const;
  const ValueTolerance& toleranceFor(const std::string& var) const;
};

struct EventMatch {
  std::optional<MissionEvent> a, b;  // both set when matched
};

struct CompareReport {
  std::string path_a, path_b;
  bool aligned = false;  // both runs have the alignment event
  EventWindow window_a, window_b;
  std::vector<EventMatch> events;           // by mission time (A's where matched)
  double worst_time_diff = 0;               // s, over matched events
  TrackDeviation track_ab, track_ba;        // A's points against B's path, and the reverse
  double worst_event_distance = 0;          // m between the runs' positions at matched events
  std::vector<std::string> only_a, only_b;  // presence: variables one run lacks
  std::vector<std::string> problems;        // one line per difference beyond tolerance
  bool ok() const { return problems.empty(); }
};

// Compares run `b` against run `a`. When a run lacks the alignment event the report has
// that one problem and nothing else.
CompareReport compareRuns(const RunLog& a, const RunLog& b, const CompareOptions& options);

// The report as alogcompare prints it.
void printReport(std::ostream& out, const CompareReport& report, const CompareOptions& options);
