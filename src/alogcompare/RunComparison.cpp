#include "RunComparison.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "MBUtils.h"

namespace {

std::string secs(double t) { return doubleToString(t, 1) + " s"; }

std::string eventText(const MissionEvent& e) { return e.var + "=" + e.value; }

NamePatternList patternList(const std::vector<std::string>& patterns) {
  NamePatternList list;
  for (const std::string& p : patterns) list.add(p);
  return list;
}

// Index pairs of the longest common subsequence of `a` and `b` under `same`.
template <typename Same>
std::vector<std::pair<size_t, size_t>> commonSubsequence(size_t n, size_t m, Same same) {
  std::vector<std::vector<unsigned>> len(n + 1, std::vector<unsigned>(m + 1, 0));
  for (size_t i = n; i-- > 0;)
    for (size_t j = m; j-- > 0;)
      len[i][j] = same(i, j) ? len[i + 1][j + 1] + 1 : std::max(len[i + 1][j], len[i][j + 1]);
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i = 0, j = 0; i < n && j < m;) {
    if (same(i, j) && len[i][j] == len[i + 1][j + 1] + 1) {
      out.emplace_back(i++, j++);
    } else if (len[i + 1][j] >= len[i][j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

// Matches the two runs' events variable by variable, in order, values alike within the
// variable's tolerance.
std::vector<EventMatch> matchEvents(const std::vector<MissionEvent>& a,
                                    const std::vector<MissionEvent>& b,
                                    const CompareOptions& options) {
  std::map<std::string, std::pair<std::vector<size_t>, std::vector<size_t>>> by_var;
  for (size_t i = 0; i < a.size(); ++i) by_var[a[i].var].first.push_back(i);
  for (size_t j = 0; j < b.size(); ++j) by_var[b[j].var].second.push_back(j);
  std::vector<EventMatch> out;
  for (const auto& [var, idx] : by_var) {
    const auto& [ia, ib] = idx;
    const ValueTolerance& tol = options.toleranceFor(var);
    const auto pairs = commonSubsequence(ia.size(), ib.size(), [&](size_t i, size_t j) {
      return tol.valuesMatch(a[ia[i]].value, b[ib[j]].value);
    });
    std::vector<bool> used_a(ia.size()), used_b(ib.size());
    for (const auto& [i, j] : pairs) {
      out.push_back({a[ia[i]], b[ib[j]]});
      used_a[i] = used_b[j] = true;
    }
    for (size_t i = 0; i < ia.size(); ++i)
      if (!used_a[i]) out.push_back({a[ia[i]], std::nullopt});
    for (size_t j = 0; j < ib.size(); ++j)
      if (!used_b[j]) out.push_back({std::nullopt, b[ib[j]]});
  }
  auto when = [](const EventMatch& m) { return m.a ? m.a->time : m.b->time; };
  std::stable_sort(out.begin(), out.end(),
                   [&](const EventMatch& x, const EventMatch& y) { return when(x) < when(y); });
  return out;
}

void checkEvents(CompareReport& r, const CompareOptions& options) {
  std::vector<const EventMatch*> matched;
  for (const EventMatch& m : r.events) {
    if (!m.b) {
      r.problems.push_back("only in A: " + eventText(*m.a) + " at " + secs(m.a->time));
      continue;
    }
    if (!m.a) {
      r.problems.push_back("only in B: " + eventText(*m.b) + " at " + secs(m.b->time));
      continue;
    }
    matched.push_back(&m);
    const double diff = m.b->time - m.a->time;
    r.worst_time_diff = std::max(r.worst_time_diff, std::fabs(diff));
    const double allowed =
        options.time_abs +
        options.time_pct / 100 * std::max(std::fabs(m.a->time), std::fabs(m.b->time));
    if (std::fabs(diff) > allowed)
      r.problems.push_back("time: " + eventText(*m.a) + " at " + secs(m.a->time) + " in A, " +
                           secs(m.b->time) + " in B (" + (diff > 0 ? "+" : "") +
                           doubleToString(diff, 1) + " s, tolerance " + doubleToString(allowed, 1) +
                           " s)");
  }
  // Order: an event that comes clearly later in A must not come clearly earlier in B.
  for (size_t j = 0; j < matched.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      const EventMatch& x = *matched[i];
      const EventMatch& y = *matched[j];
      if (x.a->time + options.order_slack < y.a->time &&
          y.b->time + options.order_slack < x.b->time) {
        r.problems.push_back("order: " + eventText(*x.a) + " comes before " + eventText(*y.a) +
                             " in A (" + secs(x.a->time) + ", " + secs(y.a->time) +
                             "), after it in B (" + secs(x.b->time) + ", " + secs(y.b->time) + ")");
        break;
      }
    }
  }
}

void checkTrack(CompareReport& r, const RunLog& a, const RunLog& b, const CompareOptions& options) {
  const auto ta = trackOf(a, options.track_x, options.track_y, r.window_a.align, r.window_a.align,
                          r.window_a.end);
  const auto tb = trackOf(b, options.track_x, options.track_y, r.window_b.align, r.window_b.align,
                          r.window_b.end);
  const std::string what = options.track_x + "/" + options.track_y;
  if (ta.empty() || tb.empty()) {
    r.problems.push_back("track: no " + what + " positions in " + (ta.empty() ? "A" : "B"));
    return;
  }
  r.track_ab = trackDeviation(ta, tb);
  r.track_ba = trackDeviation(tb, ta);
  for (const TrackDeviation* d : {&r.track_ab, &r.track_ba}) {
    if (d->max <= options.track_tol) continue;
    const bool ab = d == &r.track_ab;
    r.problems.push_back(std::string("track: ") + (ab ? "A" : "B") + " at (" +
                         doubleToString(d->worst.x, 1) + "," + doubleToString(d->worst.y, 1) +
                         ") " + secs(d->worst.time) + " is " + doubleToString(d->max, 1) +
                         " m from " + (ab ? "B" : "A") + "'s path (tolerance " +
                         doubleToStringX(options.track_tol) + " m)");
  }
  for (const EventMatch& m : r.events) {
    if (!m.a || !m.b) continue;
    const auto pa = positionAt(ta, m.a->time);
    const auto pb = positionAt(tb, m.b->time);
    if (pa && pb)
      r.worst_event_distance =
          std::max(r.worst_event_distance, std::hypot(pa->x - pb->x, pa->y - pb->y));
  }
}

void checkPresence(CompareReport& r, const RunLog& a, const RunLog& b,
                   const CompareOptions& options) {
  const NamePatternList presence = patternList(options.presence);
  if (presence.empty()) return;
  auto pick = [&](const RunLog& log) {
    std::set<std::string> out;
    for (const std::string& v : log.variables())
      if (presence.matchesName(v)) out.insert(v);
    return out;
  };
  const auto va = pick(a);
  const auto vb = pick(b);
  std::set_difference(va.begin(), va.end(), vb.begin(), vb.end(), std::back_inserter(r.only_a));
  std::set_difference(vb.begin(), vb.end(), va.begin(), va.end(), std::back_inserter(r.only_b));
  for (const std::string& v : r.only_a) r.problems.push_back("variable only in A: " + v);
  for (const std::string& v : r.only_b) r.problems.push_back("variable only in B: " + v);
}

// The run's window, or nullopt (and a problem) without the alignment event.
std::optional<EventWindow> windowOf(const RunLog& log, const char* name,
                                    const CompareOptions& options,
                                    std::vector<std::string>& problems) {
  const auto align = log.firstPost(options.align.var, options.align.value);
  if (!align) {
    problems.push_back(std::string(name) + " (" + log.path() + ") never posts " +
                       options.align.text() + ", the alignment event");
    return std::nullopt;
  }
  EventWindow w{*align, std::numeric_limits<double>::infinity()};
  if (options.end) {
    const auto end = log.firstPost(options.end->var, options.end->value, *align);
    if (end)
      w.end = *end + options.end_margin;
    else
      problems.push_back(std::string(name) + " never posts " + options.end->text() +
                         ", the end of the window");
  }
  return w;
}

}  // namespace

bool EventSpec::parse(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) return false;
  var = stripBlankEnds(text.substr(0, eq));
  value = stripBlankEnds(text.substr(eq + 1));
  return !var.empty() && !strContainsWhite(var);
}

NamePatternList CompareOptions::wanted() const {
  NamePatternList list = patternList(event_vars);
  list.add(align.var);
  if (end) list.add(end->var);
  if (track) {
    list.add(track_x);
    list.add(track_y);
  }
  return list;
}

const ValueTolerance& CompareOptions::toleranceFor(const std::string& var) const {
  const auto it = var_value_tol.find(var);
  return it == var_value_tol.end() ? value_tol : it->second;
}

CompareReport compareRuns(const RunLog& a, const RunLog& b, const CompareOptions& options) {
  CompareReport r;
  r.path_a = a.path();
  r.path_b = b.path();
  const auto wa = windowOf(a, "A", options, r.problems);
  const auto wb = windowOf(b, "B", options, r.problems);
  if (!wa || !wb) return r;
  r.aligned = true;
  r.window_a = *wa;
  r.window_b = *wb;
  const NamePatternList vars = patternList(options.event_vars);
  r.events =
      matchEvents(missionEvents(a, vars, r.window_a), missionEvents(b, vars, r.window_b), options);
  checkEvents(r, options);
  if (options.track) checkTrack(r, a, b, options);
  checkPresence(r, a, b, options);
  return r;
}

void printReport(std::ostream& out, const CompareReport& r, const CompareOptions& options) {
  out << "A: " << r.path_a << "\nB: " << r.path_b << "\n";
  if (r.aligned) {
    out << "Aligned on " << options.align.text() << ": A at " << doubleToString(r.window_a.align, 2)
        << ", B at " << doubleToString(r.window_b.align, 2) << " (log time)\n";
    if (options.end && std::isfinite(r.window_a.end) && std::isfinite(r.window_b.end))
      out << "Window to " << options.end->text() << ": A "
          << secs(r.window_a.end - options.end_margin - r.window_a.align) << ", B "
          << secs(r.window_b.end - options.end_margin - r.window_b.align) << "\n";
    out << "\nEvents (s after alignment)" << std::setw(28) << "A" << std::setw(10) << "B"
        << std::setw(10) << "B-A"
        << "\n";
    for (const EventMatch& m : r.events) {
      const MissionEvent& e = m.a ? *m.a : *m.b;
      std::string text = "  " + eventText(e);
      if (m.a && m.b && m.a->value != m.b->value) text += " (B: " + m.b->value + ")";
      if (text.size() > 43) text = text.substr(0, 40) + "...";
      out << std::left << std::setw(44) << text << std::right;
      out << std::setw(10) << (m.a ? doubleToString(m.a->time, 1) : "-");
      out << std::setw(10) << (m.b ? doubleToString(m.b->time, 1) : "-");
      if (m.a && m.b) out << std::setw(10) << doubleToString(m.b->time - m.a->time, 1);
      out << "\n";
    }
    out << "Largest time difference of matched events: " << secs(r.worst_time_diff)
        << " (tolerance " << doubleToStringX(options.time_abs) << " s + "
        << doubleToStringX(options.time_pct) << "%)\n";
    if (options.track && r.track_ab.points > 0 && r.track_ba.points > 0) {
      out << "Track " << options.track_x << "/" << options.track_y << ": A from B's path max "
          << doubleToString(r.track_ab.max, 1) << " m, mean " << doubleToString(r.track_ab.mean, 2)
          << " m; B from A's path max " << doubleToString(r.track_ba.max, 1) << " m, mean "
          << doubleToString(r.track_ba.mean, 2) << " m (tolerance "
          << doubleToStringX(options.track_tol) << " m)\n";
      out << "Positions at matched events: at most " << doubleToString(r.worst_event_distance, 1)
          << " m apart\n";
    }
  }
  out << "\n";
  if (r.ok()) {
    out << "Same within tolerances.\n";
    return;
  }
  for (const std::string& p : r.problems) out << "! " << p << "\n";
  out << r.problems.size() << " difference(s) beyond tolerances.\n";
}
