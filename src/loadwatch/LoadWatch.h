// uLoadWatch's bookkeeping (users guide 51.1-51.2), free of MOOS. Apps are known by the
// upper-case prefix of their <APP>_ITER_GAP / <APP>_ITER_LEN variables; thresholds name an
// app in any case or `any` (the fallback).
//
// A gap above the app's threshold is an offense; the first breach_trigger offenses of each
// app are forgiven (default 1: start-up work often makes one long gap), every later one is
// a breach. With near_breach_thresh f in (0,1), a gap above 1 + f * (thresh - 1) but not
// above thresh is a near breach: the fraction of the way from the normal gap (1) to the
// threshold, which makes the guide's example true (thresh 2.0, f 0.6: near at 1.6).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

struct LoadStats {
  double gap_sum = 0, gap_max = 0;
  unsigned gaps = 0;
  double len_sum = 0, len_max = 0;
  unsigned lens = 0;
  unsigned offenses = 0;  // gaps above the threshold, forgiven ones included
  double avgGap() const { return gaps ? gap_sum / gaps : 0; }
  double avgLen() const { return lens ? len_sum / lens : 0; }
};

struct LoadEvent {
  bool near = false;  // a near breach, else a breach
  std::string app;
  double gap = 0;
  double thresh = 0;
  std::string text() const;  // "PHELMIVP ITER_GAP 3.2 over thresh 1.5" / "... near ..."
};

class LoadWatch {
 public:
  // "app=pHelmIvP, gapthresh=1.5"; false with `why` on a bad one.
  bool addThresh(const std::string& spec, std::string& why);
  void setBreachTrigger(unsigned n) { m_trigger = n; }
  void setNearBreachThresh(double f) { m_near = f; }

  // The app's threshold (its own, else `any`'s), if any.
  std::optional<double> threshold(const std::string& app) const;
  std::optional<LoadEvent> onGap(const std::string& app, double gap);
  void onLen(const std::string& app, double len);

  unsigned breachCount() const { return m_breaches; }
  unsigned nearBreachCount() const { return m_near_breaches; }
  // Apps with at least one (near) breach, in the order of their first one, comma-joined.
  std::string breachList() const { return join(m_breach_apps); }
  std::string nearBreachList() const { return join(m_near_apps); }
  unsigned breachTrigger() const { return m_trigger; }
  std::optional<double> nearBreachThresh() const { return m_near; }
  const std::map<std::string, double>& thresholds() const { return m_thresh; }
  const std::map<std::string, LoadStats>& stats() const { return m_stats; }

 private:
  static std::string join(const std::vector<std::string>& apps);
  std::map<std::string, double> m_thresh;  // upper-case app (or ANY) -> gap threshold
  unsigned m_trigger = 1;
  std::optional<double> m_near;
  std::map<std::string, LoadStats> m_stats;
  unsigned m_breaches = 0;
  unsigned m_near_breaches = 0;
  std::vector<std::string> m_breach_apps;
  std::vector<std::string> m_near_apps;
};
