#include "LoiterEngine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "AngleUtils.h"
#include "GeomUtils.h"

void LoiterEngine::setPolygon(const XYPolygon& poly) {
  m_poly = poly;
  rebuildOrder();
  resetAcquire();
}

void LoiterEngine::setClockwise(bool clockwise) {
  if (clockwise == m_clockwise) return;
  m_clockwise = clockwise;
  rebuildOrder();
  // The vertex ahead in the old direction is behind in the new one: pick afresh.
  resetAcquire();
}

void LoiterEngine::setCenter(double x, double y) {
  if (empty()) return;
  m_poly.shift_horz(x - m_poly.get_centroid_x());
  m_poly.shift_vert(y - m_poly.get_centroid_y());
  rebuildOrder();
  resetAcquire();
}

void LoiterEngine::setSpiralFactor(double f) { m_spiral_factor = std::clamp(f, 0.0, 100.0); }

void LoiterEngine::rebuildOrder() {
  // The engine visits its list front to back, so the list is the polygon turned to the
  // wanted direction.
  XYSegList order;
  for (unsigned int i = 0; i < m_poly.size(); ++i) order.add_vertex(m_poly.get_point(i));
  m_order_reversed = m_poly.size() > 2 && m_poly.is_clockwise() != m_clockwise;
  if (m_order_reversed) order.reverse();
  m_engine.setSegList(order);
  m_engine.setRepeatForever(true);
}

unsigned int LoiterEngine::getCurrVertex() const { return m_engine.getCurrIndex(); }

XYPolygon LoiterEngine::getTraversalPolygon() const {
  XYPolygon out = m_poly;
  out.clear();
  const XYSegList& order = m_engine.getSegList();
  for (unsigned int i = 0; i < order.size(); ++i) out.add_vertex(order.get_point(i));
  return out;
}

XYPoint LoiterEngine::getTarget() const { return m_engine.getPoint(); }

std::string LoiterEngine::getMode() const {
  if (!m_acquire) return "stable";
  return std::string(m_stable_once ? "recovering_" : "acquiring_") +
         (m_internal ? "internal" : "external");
}

unsigned int LoiterEngine::smoothestEntry(const XYSegList& order, bool clockwise, double osx,
                                          double osy, double& turn) {
  // The smoothest entry: the vertex where the turn from the approach line onto the next
  // edge, in the loiter direction, is least. For a circle that is the tangent point.
  const unsigned int n = order.size();
  unsigned int best = 0;
  double best_turn = std::numeric_limits<double>::max();
  double best_dist = std::numeric_limits<double>::max();
  for (unsigned int j = 0; j < n; ++j) {
    const XYPoint a = order.get_point(j);
    const XYPoint b = order.get_point((j + 1) % n);
    const double in = relAng(osx, osy, a.x(), a.y());
    const double out = relAng(a.x(), a.y(), b.x(), b.y());
    const double t = clockwise ? angle360(out - in) : angle360(in - out);
    const double dist = distPointToPoint(osx, osy, a.x(), a.y());
    if (t < best_turn - 1e-9 || (std::fabs(t - best_turn) <= 1e-9 && dist < best_dist)) {
      best = j;
      best_turn = t;
      best_dist = dist;
    }
  }
  turn = best_turn;
  return best;
}

unsigned int LoiterEngine::approachExternal(double osx, double osy) const {
  double turn = 0;
  return smoothestEntry(m_engine.getSegList(), m_clockwise, osx, osy, turn);
}

unsigned int LoiterEngine::approachInternal(double osx, double osy) const {
  // A pseudo spiral (§26.3.6): of the vertices up to half a turn ahead in the loiter
  // direction, the one furthest ahead whose line still leads outward steeply enough. The
  // spiral factor sets how shallow that may be: 0 means straight out, 100 up to 80 degrees
  // off straight out. Every pick leads outward, so the boundary is always reached.
  const XYSegList& order = m_engine.getSegList();
  const unsigned int n = order.size();
  const double cx = m_poly.get_centroid_x();
  const double cy = m_poly.get_centroid_y();
  const double rho = distPointToPoint(cx, cy, osx, osy);
  if (rho < 1e-9) return 0;
  const double ux = (osx - cx) / rho;
  const double uy = (osy - cy) / rho;
  const double theta = relAng(cx, cy, osx, osy);
  const double min_outward = std::cos(degToRadians(m_spiral_factor * 0.8));

  unsigned int best = 0;
  double best_ahead = -1;
  unsigned int most_outward = 0;
  double best_outward = -2;
  for (unsigned int j = 0; j < n; ++j) {
    const XYPoint v = order.get_point(j);
    const double dx = v.x() - osx;
    const double dy = v.y() - osy;
    const double len = std::hypot(dx, dy);
    if (len < 1e-9) return j;
    const double outward = (dx * ux + dy * uy) / len;
    if (outward > best_outward) {
      best_outward = outward;
      most_outward = j;
    }
    const double alpha = relAng(cx, cy, v.x(), v.y());
    const double ahead = m_clockwise ? angle360(alpha - theta) : angle360(theta - alpha);
    if (ahead < 180 && outward >= min_outward - 1e-9 && ahead > best_ahead) {
      best_ahead = ahead;
      best = j;
    }
  }
  return best_ahead >= 0 ? best : most_outward;
}

void LoiterEngine::update(double osx, double osy) {
  if (empty()) return;
  m_internal = m_poly.contains(osx, osy);
  m_dist_to_poly = m_internal ? 0 : m_poly.dist_to_poly(osx, osy);
  double to_boundary = m_dist_to_poly;
  if (m_internal) {
    to_boundary = std::numeric_limits<double>::max();
    for (unsigned int i = 0; i < m_poly.edge_count(); ++i) {
      double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
      m_poly.get_edge(i, x1, y1, x2, y2);
      to_boundary = std::min(to_boundary, distPointToSeg(x1, y1, x2, y2, osx, osy));
    }
  }
  const bool stable_zone = to_boundary <= m_acquire_dist;
  if (!m_acquire && !stable_zone) m_acquire = true;  // drifted off: recover

  // Outside the stable zone the approach vertex is chosen afresh on every update (§26.4):
  // deep inside, spiral out; further outside, enter smoothly. Within the zone the choice
  // holds until arrival: close to the boundary the best entry keeps moving to the next
  // vertex ahead, and the vehicle would chase it round without ever arriving.
  if (m_acquire && (!stable_zone || !m_approach_chosen)) {
    const unsigned int j =
        (m_internal && !stable_zone) ? approachInternal(osx, osy) : approachExternal(osx, osy);
    if (j != m_engine.getCurrIndex()) m_engine.setCurrIndex(j);
    m_approach_chosen = true;
  }
  // Acquisition ends on reaching the stable zone, not the approach vertex (the guide says
  // the vertex; the original's logs switch to stable 10 m out: Charlie 8 s, Delta 15 s
  // before the vertex). The vertex chosen stays the target.
  if (m_acquire && stable_zone && m_approach_chosen) {
    m_acquire = false;
    m_stable_once = true;
  }

  const unsigned int capture_before = m_engine.getCaptureHits();
  const unsigned int total_before = m_engine.getTotalHits();
  const auto status = m_engine.setNextWaypoint(osx, osy);
  if (status != WaypointEngine::Status::Advanced && status != WaypointEngine::Status::Cycled)
    return;
  const unsigned int captured = m_engine.getCaptureHits() - capture_before;
  m_capture_hits += captured;
  m_nonmono_hits += (m_engine.getTotalHits() - total_before) - captured;
  if (m_acquire) {
    m_acquire = false;
    m_stable_once = true;
  }
}

bool LoiterEngine::bestClockwise(const XYPolygon& poly, double osx, double osy, double heading) {
  if (poly.size() > 2 && !poly.contains(osx, osy)) {
    XYSegList cw, ccw;
    for (unsigned int i = 0; i < poly.size(); ++i) cw.add_vertex(poly.get_point(i));
    if (!poly.is_clockwise()) cw.reverse();
    ccw = cw;
    ccw.reverse();
    double cw_turn = 0, ccw_turn = 0;
    smoothestEntry(cw, true, osx, osy, cw_turn);
    smoothestEntry(ccw, false, osx, osy, ccw_turn);
    if (std::fabs(cw_turn - ccw_turn) > 1e-6) return cw_turn < ccw_turn;
  }
  // Compass frame (x east, y north): a heading that turns the vehicle's bearing from the
  // centre clockwise has a negative cross product with the radius vector.
  const double rx = osx - poly.get_centroid_x();
  const double ry = osy - poly.get_centroid_y();
  const double hx = std::sin(degToRadians(heading));
  const double hy = std::cos(degToRadians(heading));
  return rx * hy - ry * hx <= 0;
}
