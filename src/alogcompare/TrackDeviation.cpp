#include "TrackDeviation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace {

// The original stamps a simulator iteration's posts alike; a client whose posts are stamped
// one by one puts microseconds between its x and y.
constexpr double kPairGap = 0.01;

double segmentDistance(const TrackPoint& p, const TrackPoint& a, const TrackPoint& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

std::vector<TrackPoint> trackOf(const RunLog& log, const std::string& xvar, const std::string& yvar,
                                double align, double from, double to) {
  std::vector<TrackPoint> out;
  bool have_x = false;
  double x = 0, x_time = 0;
  for (const LogPost& p : log.posts()) {
    if (p.time > to) break;
    if (p.var == xvar) {
      x = std::atof(p.value.c_str());
      x_time = p.time;
      have_x = true;
    } else if (p.var == yvar && have_x && p.time - x_time <= kPairGap && p.time >= from) {
      out.push_back({p.time - align, x, std::atof(p.value.c_str())});
      have_x = false;
    }
  }
  return out;
}

std::optional<TrackPoint> positionAt(const std::vector<TrackPoint>& track, double time) {
  if (track.empty() || time < track.front().time || time > track.back().time) return std::nullopt;
  const auto after = std::lower_bound(track.begin(), track.end(), time,
                                      [](const TrackPoint& p, double t) { return p.time < t; });
  if (after == track.begin()) return *after;
  const TrackPoint& b = *after;
  const TrackPoint& a = *(after - 1);
  const double f = b.time > a.time ? (time - a.time) / (b.time - a.time) : 0;
  return TrackPoint{time, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

TrackDeviation trackDeviation(const std::vector<TrackPoint>& from,
                              const std::vector<TrackPoint>& to) {
  TrackDeviation out;
  if (from.empty() || to.empty()) return out;
  double sum = 0;
  for (const TrackPoint& p : from) {
    double best = std::numeric_limits<double>::infinity();
    if (to.size() == 1) best = std::hypot(p.x - to[0].x, p.y - to[0].y);
    for (size_t i = 1; i < to.size(); ++i)
      best = std::min(best, segmentDistance(p, to[i - 1], to[i]));
    sum += best;
    if (best > out.max || out.points == 0) {
      out.max = best;
      out.worst = p;
    }
    ++out.points;
  }
  out.mean = sum / static_cast<double>(out.points);
  return out;
}
