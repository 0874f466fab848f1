#include "ConvoyTail.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"

namespace {

double dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

// Ghost markers kept behind the tail for the track error.
constexpr size_t kGhosts = 3;

}  // namespace

std::vector<ConvoyMarker> ConvoyTail::addLeadPosition(double x, double y) {
  m_lead_x = x;
  m_lead_y = y;
  m_have_lead = true;
  if (m_markers.empty() ||
      dist(x, y, m_markers.back().x, m_markers.back().y) > m_settings.inter_mark_range)
    m_markers.push_back({x, y, m_next_id++});
  std::vector<ConvoyMarker> dropped;
  while (m_markers.size() > 1 && tailLength() > m_settings.tail_length_max) {
    dropped.push_back(m_markers.front());
    m_markers.pop_front();
  }
  return dropped;
}

std::optional<ConvoyMarker> ConvoyTail::checkCapture(double x, double y) {
  if (m_markers.empty()) return std::nullopt;
  const ConvoyMarker& m = m_markers.front();
  const double r = dist(x, y, m.x, m.y);
  bool captured = r < m_settings.capture_radius;
  // Inside the slip radius, a marker already abeam or behind (the angle ownship-marker-next
  // under 90 degrees) counts as reached.
  if (!captured && r < m_settings.slip_radius && m_markers.size() > 1) {
    const ConvoyMarker& next = m_markers[1];
    const double a1 = relAng(m.x, m.y, x, y);
    const double a2 = relAng(m.x, m.y, next.x, next.y);
    captured = angleDiff(a1, a2) < 90;
  }
  if (!captured) return std::nullopt;
  const ConvoyMarker out = m;
  m_ghosts.push_back(out);
  if (m_ghosts.size() > kGhosts) m_ghosts.pop_front();
  m_markers.pop_front();
  return out;
}

double ConvoyTail::tailLength() const {
  double len = 0;
  for (size_t i = 1; i < m_markers.size(); ++i)
    len += dist(m_markers[i - 1].x, m_markers[i - 1].y, m_markers[i].x, m_markers[i].y);
  if (!m_markers.empty() && m_have_lead)
    len += dist(m_lead_x, m_lead_y, m_markers.back().x, m_markers.back().y);
  return len;
}

double ConvoyTail::convoyRange(double osx, double osy) const {
  if (m_markers.empty()) return m_have_lead ? dist(osx, osy, m_lead_x, m_lead_y) : 0;
  return tailLength() + tailRange(osx, osy);
}

double ConvoyTail::tailRange(double osx, double osy) const {
  if (m_markers.empty()) return 0;
  return dist(osx, osy, aft().x, aft().y);
}

double ConvoyTail::tailAngle(double osx, double osy) const {
  if (m_markers.size() < 2) return 0;
  const double a1 = relAng(aft().x, aft().y, osx, osy);
  const double a2 = relAng(aft().x, aft().y, m_markers[1].x, m_markers[1].y);
  return 180 - angleDiff(a1, a2);
}

double ConvoyTail::trackError(double osx, double osy) const {
  std::vector<ConvoyMarker> line(m_ghosts.begin(), m_ghosts.end());
  line.insert(line.end(), m_markers.begin(), m_markers.end());
  if (line.empty()) return 0;
  if (line.size() == 1) return dist(osx, osy, line[0].x, line[0].y);
  double best = -1;
  for (size_t i = 1; i < line.size(); ++i) {
    const double d = distPointToSeg(line[i - 1].x, line[i - 1].y, line[i].x, line[i].y, osx, osy);
    if (best < 0 || d < best) best = d;
  }
  return best;
}
