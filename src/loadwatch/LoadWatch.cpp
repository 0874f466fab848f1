#include "LoadWatch.h"

#include <algorithm>

#include "MBUtils.h"

std::string LoadEvent::text() const {
  return app + " ITER_GAP " + doubleToStringX(gap, 2) + (near ? " near" : " over") + " thresh " +
         doubleToStringX(thresh, 2);
}

bool LoadWatch::addThresh(const std::string& spec, std::string& why) {
  std::string app, value;
  for (const std::string& part : parseString(spec, ',')) {
    std::string v = part;
    const std::string key = tolower(stripBlankEnds(biteString(v, '=')));
    if (key == "app")
      app = stripBlankEnds(v);
    else if (key == "gapthresh")
      value = stripBlankEnds(v);
    else
      return why = "unknown field '" + key + "' (expected app=NAME, gapthresh=N)", false;
  }
  double thresh = 0;
  if (app.empty() || !setPosDoubleOnString(thresh, value))
    return why = "expected thresh = app=NAME, gapthresh=N (N > 0)", false;
  m_thresh[toupper(app)] = thresh;
  return true;
}

std::optional<double> LoadWatch::threshold(const std::string& app) const {
  auto it = m_thresh.find(toupper(app));
  if (it == m_thresh.end()) it = m_thresh.find("ANY");
  if (it == m_thresh.end()) return std::nullopt;
  return it->second;
}

std::optional<LoadEvent> LoadWatch::onGap(const std::string& app, double gap) {
  LoadStats& s = m_stats[app];
  s.gap_sum += gap;
  s.gap_max = s.gaps ? std::max(s.gap_max, gap) : gap;
  ++s.gaps;
  auto thresh = threshold(app);
  if (!thresh) return std::nullopt;
  auto note = [&](std::vector<std::string>& list) {
    if (std::find(list.begin(), list.end(), app) == list.end()) list.push_back(app);
  };
  if (gap > *thresh) {
    if (++s.offenses <= m_trigger) return std::nullopt;
    ++m_breaches;
    note(m_breach_apps);
    return LoadEvent{false, app, gap, *thresh};
  }
  if (m_near && gap > 1 + *m_near * (*thresh - 1)) {
    ++m_near_breaches;
    note(m_near_apps);
    return LoadEvent{true, app, gap, *thresh};
  }
  return std::nullopt;
}

void LoadWatch::onLen(const std::string& app, double len) {
  LoadStats& s = m_stats[app];
  s.len_sum += len;
  s.len_max = s.lens ? std::max(s.len_max, len) : len;
  ++s.lens;
}

std::string LoadWatch::join(const std::vector<std::string>& apps) {
  std::string out;
  for (const std::string& a : apps) out += (out.empty() ? "" : ",") + a;
  return out;
}
