#include "WaypointEngine.h"

#include <cmath>

#include "GeomUtils.h"

void WaypointEngine::setSegList(const XYSegList& points) {
  m_original = points;
  m_points = points;
  if (m_reverse) m_points.reverse();
  reset();
  m_capture_hits = 0;
  m_slip_hits = 0;
}

void WaypointEngine::setReverse(bool reverse) {
  if (reverse == m_reverse) return;
  m_reverse = reverse;
  setSegList(m_original);
}

void WaypointEngine::reset() {
  m_index = 0;
  m_cycles = 0;
  m_closest = -1;
}

void WaypointEngine::setCurrIndex(unsigned int i) {
  if (i >= m_points.size()) return;
  m_index = i;
  m_closest = -1;
}

bool WaypointEngine::reached(double osx, double osy, double dist) {
  if (m_capture_line != CaptureLine::Absolute) {
    if (dist < m_capture_radius) {
      ++m_capture_hits;
      return true;
    }
    // Non-monotonic arrival: inside the slip radius and now moving away.
    if (m_slip_radius > m_capture_radius && m_closest >= 0 && dist > m_closest &&
        m_closest <= m_slip_radius) {
      ++m_slip_hits;
      return true;
    }
  }
  if (m_capture_line != CaptureLine::Off && m_prev.valid()) {
    // Past the line through the waypoint perpendicular to the leg: the angle at the
    // waypoint between the leg's start and ownship is 90 degrees or more.
    const XYPoint wpt = getPoint();
    const double ax = m_prev.x() - wpt.x();
    const double ay = m_prev.y() - wpt.y();
    const double bx = osx - wpt.x();
    const double by = osy - wpt.y();
    if ((ax != 0 || ay != 0) && ax * bx + ay * by <= 0) {
      ++m_capture_hits;
      return true;
    }
  }
  return false;
}

WaypointEngine::Status WaypointEngine::setNextWaypoint(double osx, double osy) {
  if (empty()) return Status::EmptySegList;
  const XYPoint wpt = getPoint();
  const double dist = distPointToPoint(osx, osy, wpt.x(), wpt.y());
  const bool hit = reached(osx, osy, dist);
  if (!hit) {
    if (m_closest < 0 || dist < m_closest) m_closest = dist;
    return Status::InTransit;
  }
  m_prev = wpt;
  m_closest = -1;
  if (++m_index < m_points.size()) return Status::Advanced;
  m_index = 0;
  ++m_cycles;
  if (m_toggle) m_points.reverse();
  if (m_forever || m_cycles <= m_repeat) return Status::Cycled;
  return Status::Completed;
}
