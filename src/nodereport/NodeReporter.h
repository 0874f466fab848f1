// The logic of pNodeReporter (users guide ch. 52): it keeps the latest navigation and helm
// state and, when asked each iteration, decides whether a report is due (blackout,
// extrapolation) and builds it. No MOOS here, so every option is tested directly.
#pragma once

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "MOOSGeodesy.h"
#include "NodeRecord.h"
#include "NodeRider.h"

enum class CrossFillPolicy { Literal, FillEmpty, Global, FillLatest };

struct NodeReporterConfig {
  std::string name;  // the community
  std::string platform_type = "unknown";
  std::string platform_color;
  std::string group;
  double platform_length = 0;  // 0: from the type's default when it has one
  double platform_beam = 0;
  double nohelm_threshold = 5;  // s without IVPHELM_STATE before MODE=NOHELM-SECS
  CrossFillPolicy crossfill = CrossFillPolicy::Literal;
  bool coord_policy_global = false;  // report lat/lon only
  bool extrap_enabled = false;
  double extrap_pos_thresh = 0.25;  // m
  double extrap_hdg_thresh = 1;     // deg
  double extrap_max_gap = 5;        // s
  double blackout_interval = 0;     // s
  double blackout_variance = 0;     // s
};

// "literal", "fill-empty", "global", "fill-latest" (also "use-latest").
std::optional<CrossFillPolicy> parseCrossFillPolicy(const std::string& s);
// The guide's rough lengths for known platform types (kayak 4, ship 18...), else 0.
double defaultPlatformLength(const std::string& type);

class NodeReporter {
 public:
  explicit NodeReporter(NodeReporterConfig cfg = {});
  NodeReporterConfig& config() { return m_cfg; }
  void setGeodesy(const CMOOSGeodesy& g) { m_geo = g; }
  // The blackout spread's random draws (entropy by default; fixed in lock-step).
  void seed(uint32_t s) { m_rng.seed(s); }

  // Navigation input by suffix of its NAV_ variable: X, Y, LAT, LONG, SPEED, HEADING,
  // DEPTH, YAW. False for any other suffix.
  bool onNav(const std::string& suffix, double value, double now);
  void onHelmState(const std::string& state, double now);
  void onHelmSummary(const std::string& summary);
  void onAllStop(const std::string& s) { m_allstop = s; }
  void onLoadWarning(const std::string& s) { m_load_warning = s; }

  // platform_aspect = KEY=VAL (a second one with the same KEY replaces the first).
  bool addAspect(const std::string& spec);
  bool addRider(const std::string& spec, std::string& why);
  const std::vector<NodeRider>& riders() const { return m_riders; }
  // Mail for a rider's variable; false if no rider watches it.
  bool onRiderMail(const std::string& var, double value);
  bool onRiderMail(const std::string& var, const std::string& value);

  // MODE field per guide 52.2.2.
  std::string helmMode(double now) const;
  // The report for this iteration, or nothing while a blackout or extrapolation holds it
  // back (or before any navigation arrived).
  std::optional<NodeRecord> makeReport(double now);
  unsigned long reportsMade() const { return m_index; }

 private:
  struct Timed {
    double value = 0;
    double time = -1;
    bool set() const { return time >= 0; }
  };
  NodeRecord build(double now);
  bool due(double now, const NodeRecord& rec);
  void resolvePositions(std::optional<double>& x, std::optional<double>& y,
                        std::optional<double>& lat, std::optional<double>& lon) const;

  NodeReporterConfig m_cfg;
  CMOOSGeodesy m_geo;
  std::map<std::string, Timed> m_nav;
  std::string m_helm_state;
  double m_helm_time = -1;
  std::string m_helm_modes;
  std::string m_allstop;
  std::string m_load_warning;
  std::vector<std::pair<std::string, std::string>> m_aspects;
  std::vector<NodeRider> m_riders;

  unsigned long m_index = 0;
  std::optional<NodeRecord> m_last_report;
  double m_last_report_time = -1;
  double m_blackout_current = 0;
  std::mt19937 m_rng{std::random_device{}()};
};
