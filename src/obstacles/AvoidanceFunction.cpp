#include "AvoidanceFunction.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "AngleUtils.h"
#include "GeomUtils.h"

namespace {

// The turn's sampling when building (the exact utility samples twenty times finer).
constexpr double kArcStepDeg = 1;

double ramp(const AvoidanceModel& m, double cpa) {
  if (cpa <= m.min_util_cpa) return 0;
  if (cpa >= m.max_util_cpa) return 100;
  return 100 * (cpa - m.min_util_cpa) / (m.max_util_cpa - m.min_util_cpa);
}

// The obstacle as plain arrays, for the tens of thousands of distance and ray queries one
// function takes (XYPolygon's general queries cost a trigonometric call per edge).
class Convex {
 public:
  explicit Convex(const XYPolygon& p) {
    for (unsigned int i = 0; i < p.size(); ++i) {
      m_x.push_back(p.get_vx(i));
      m_y.push_back(p.get_vy(i));
    }
  }
  size_t size() const { return m_x.size(); }
  double x(size_t i) const { return m_x[i]; }
  double y(size_t i) const { return m_y[i]; }

  // Inside or on the boundary: every edge turns the same way around the point.
  bool contains(double px, double py) const {
    bool pos = false, neg = false;
    for (size_t i = 0, n = size(); i < n; ++i) {
      const size_t j = (i + 1) % n;
      const double c = (m_x[j] - m_x[i]) * (py - m_y[i]) - (m_y[j] - m_y[i]) * (px - m_x[i]);
      pos = pos || c > 0;
      neg = neg || c < 0;
    }
    return !(pos && neg);
  }

  double dist(double px, double py) const {
    if (contains(px, py)) return 0;
    double best = 1e300;
    for (size_t i = 0, n = size(); i < n; ++i) {
      const size_t j = (i + 1) % n;
      const double ex = m_x[j] - m_x[i], ey = m_y[j] - m_y[i];
      const double wx = px - m_x[i], wy = py - m_y[i];
      const double len2 = ex * ex + ey * ey;
      const double t = len2 > 0 ? std::clamp((wx * ex + wy * ey) / len2, 0.0, 1.0) : 0;
      const double dx = wx - t * ex, dy = wy - t * ey;
      best = std::min(best, dx * dx + dy * dy);
    }
    return std::sqrt(best);
  }

  // Distance along the ray (unit direction) to the first edge it meets, -1 if none.
  double hit(double ox, double oy, double dx, double dy) const {
    double best = -1;
    for (size_t i = 0, n = size(); i < n; ++i) {
      const size_t j = (i + 1) % n;
      const double ex = m_x[j] - m_x[i], ey = m_y[j] - m_y[i];
      const double denom = dx * ey - dy * ex;
      if (std::abs(denom) < 1e-12) continue;  // parallel
      const double wx = m_x[i] - ox, wy = m_y[i] - oy;
      const double t = (wx * ey - wy * ex) / denom;  // along the ray
      const double u = (wx * dy - wy * dx) / denom;  // along the edge
      if (t >= 0 && u >= 0 && u <= 1 && (best < 0 || t < best)) best = t;
    }
    return best;
  }

 private:
  std::vector<double> m_x, m_y;
};

// A ray from (ox, oy) along one course: its closest approach to the obstacle (distance
// `least` at `at` metres along), as the vertices and the ray's origin decide it.
struct Ray {
  double ox = 0, oy = 0, range = 0;  // origin and its distance to the obstacle
  double dx = 0, dy = 0;
  double at = 0, least = 0;
};

Ray castRay(const Convex& p, double ox, double oy, double range, double course) {
  Ray r;
  r.ox = ox;
  r.oy = oy;
  r.range = range;
  const double rad = course * std::numbers::pi / 180;
  r.dx = std::sin(rad);
  r.dy = std::cos(rad);
  const double hit = p.hit(ox, oy, r.dx, r.dy);
  if (hit >= 0) {
    r.at = hit;  // enters the obstacle there
    return r;
  }
  r.least = range;
  for (size_t i = 0; i < p.size(); ++i) {
    const double vx = p.x(i) - ox, vy = p.y(i) - oy;
    const double t = vx * r.dx + vy * r.dy;
    if (t <= 0) continue;
    const double d = std::abs(vx * r.dy - vy * r.dx);
    if (d < r.least) {
      r.least = d;
      r.at = t;
    }
  }
  return r;
}

// The CPA over the ray's first `length` metres.
double cpaAlong(const AvoidanceModel& m, const Convex& p, const Ray& r, double length) {
  if (length >= r.at) return r.least;
  // Before the ray's closest approach the distance only shrinks: the CPA is at the end.
  if (r.range - length >= m.max_util_cpa) return m.max_util_cpa;
  return p.dist(r.ox + r.dx * length, r.oy + r.dy * length);
}

// The turns a vehicle makes from its heading, to either side, at turn_radius: at each step
// of `step_deg` the point reached and the least distance to the obstacle so far.
class TurnArcs {
 public:
  TurnArcs(const AvoidanceModel& m, const Convex& p, double step_deg) : m_step(step_deg) {
    const int n = static_cast<int>(std::ceil(180 / step_deg)) + 1;
    for (int side : {0, 1}) {
      const double sign = side == 0 ? 1 : -1;  // right (clockwise), left
      // The centre is abeam on the turning side; a turn by `a` puts the vehicle at the
      // centre plus the radius towards heading (h - 90 * sign + a * sign).
      double cx = 0, cy = 0;
      projectPoint(m.os_heading + 90 * sign, m.turn_radius, m.os_x, m.os_y, cx, cy);
      double least = 1e300;
      for (int k = 0; k < n; ++k) {
        const double a = std::min(180.0, k * step_deg);
        Point pt;
        projectPoint(m.os_heading - 90 * sign + a * sign, m.turn_radius, cx, cy, pt.x, pt.y);
        pt.dist = p.dist(pt.x, pt.y);
        least = std::min(least, pt.dist);
        pt.least = least;
        m_arcs[side].push_back(pt);
      }
    }
  }

  // The path of `course`: the arc turning the shorter way from the heading to it, then
  // straight on from where the arc ends.
  struct Path {
    const TurnArcs* arcs = nullptr;
    int side = 0;
    double turn_deg = 0;  // the arc's angle
    double arc_len = 0;
    Ray ray;  // from the arc's end
  };
  Path path(const AvoidanceModel& m, const Convex& p, double course) const {
    Path out;
    out.arcs = this;
    const double delta = angle180(course - m.os_heading);
    out.side = delta >= 0 ? 0 : 1;
    out.turn_deg = std::abs(delta);
    out.arc_len = m.turn_radius * out.turn_deg * std::numbers::pi / 180;
    const Point& end = at(out.side, out.turn_deg);
    out.ray = castRay(p, end.x, end.y, end.dist, course);
    return out;
  }
  // The least distance over the first `length` metres of a path.
  double cpa(const AvoidanceModel& m, const Convex& p, const Path& path, double length) const {
    if (length <= path.arc_len) {
      // The sample at or past the length: it never rates the path safer than it is.
      const double deg = length / m.turn_radius * 180 / std::numbers::pi;
      return at(path.side, deg, true).least;
    }
    return std::min(at(path.side, path.turn_deg).least,
                    cpaAlong(m, p, path.ray, length - path.arc_len));
  }

 private:
  struct Point {
    double x = 0, y = 0, dist = 0, least = 0;
  };
  const Point& at(int side, double deg, bool round_up = false) const {
    const auto& arc = m_arcs[side];
    const double k = deg / m_step;
    const size_t i = static_cast<size_t>(round_up ? std::ceil(k - 1e-9) : std::round(k));
    return arc[std::min(i, arc.size() - 1)];
  }
  double m_step;
  std::vector<Point> m_arcs[2];
};

// Each course's CPA as a function of the length sailed: straight from ownship, or with
// turn_radius > 0 along the turn onto the course first.
class PathModel {
 public:
  PathModel(const AvoidanceModel& m, const Convex& p, double arc_step_deg)
      : m_m(m), m_p(p), m_range(p.dist(m.os_x, m.os_y)) {
    if (m.turn_radius > 0) m_arcs.emplace(m, p, arc_step_deg);
  }
  double range() const { return m_range; }

  struct Course {
    Ray straight;
    std::optional<TurnArcs::Path> turn;
    double least = 0;  // over the whole path: a bound for every length
  };
  Course course(double course) const {
    Course c;
    if (m_arcs) {
      c.turn = m_arcs->path(m_m, m_p, course);
      c.least = std::min(m_arcs->cpa(m_m, m_p, *c.turn, c.turn->arc_len), c.turn->ray.least);
    } else {
      c.straight = castRay(m_p, m_m.os_x, m_m.os_y, m_range, course);
      c.least = c.straight.least;
    }
    return c;
  }
  double cpa(const Course& c, double length) const {
    return c.turn ? m_arcs->cpa(m_m, m_p, *c.turn, length) : cpaAlong(m_m, m_p, c.straight, length);
  }

 private:
  const AvoidanceModel& m_m;
  const Convex& m_p;
  double m_range;
  std::optional<TurnArcs> m_arcs;
};

// A run of speed points [lo, hi] whose utility is a*index + b.
struct Run {
  int lo, hi;
  double a, b;
};

std::vector<Run> speedRuns(const std::vector<double>& u, double tol) {
  std::vector<Run> runs;
  const int n = static_cast<int>(u.size());
  // Most courses rate alike at every speed (all clear, or all blocked): one run.
  if (std::all_of(u.begin(), u.end(), [&](double v) { return std::abs(v - u[0]) <= tol; }))
    return {Run{0, n - 1, 0, u[0]}};
  int lo = 0;
  while (lo < n) {
    int hi = lo;
    double a = 0;
    for (int next = lo + 1; next < n; ++next) {
      const double slope = (u[next] - u[lo]) / (next - lo);
      bool fits = true;
      for (int k = lo + 1; k < next && fits; ++k)
        fits = std::abs(u[lo] + slope * (k - lo) - u[k]) <= tol;
      if (!fits) break;
      hi = next;
      a = slope;
    }
    runs.push_back(Run{lo, hi, a, u[lo] - a * lo});
    lo = hi + 1;
  }
  return runs;
}

bool sameRuns(const std::vector<Run>& x, const std::vector<Run>& y, double tol) {
  if (x.size() != y.size()) return false;
  for (size_t i = 0; i < x.size(); ++i) {
    const Run &p = x[i], &q = y[i];
    if (p.lo != q.lo || p.hi != q.hi) return false;
    for (int k : {p.lo, p.hi})
      if (std::abs((p.a * k + p.b) - (q.a * k + q.b)) > tol) return false;
  }
  return true;
}

// The stretch a candidate at `speed` is rated over.
double pathLength(const AvoidanceModel& m, double speed) {
  return std::max(std::max({0.0, speed, m.os_speed}) * m.allowable_ttc, m.min_path);
}

}  // namespace

struct AvoidanceUtility::Impl {
  explicit Impl(const AvoidanceModel& model)
      : m(model), p(m.obstacle), paths(m, p, kArcStepDeg / 20) {}
  AvoidanceModel m;
  Convex p;
  PathModel paths;
};

AvoidanceUtility::AvoidanceUtility(const AvoidanceModel& model)
    : m_impl(std::make_unique<Impl>(model)) {}
AvoidanceUtility::~AvoidanceUtility() = default;

double AvoidanceUtility::operator()(double course, double speed) const {
  const AvoidanceModel& m = m_impl->m;
  return ramp(m, m_impl->paths.cpa(m_impl->paths.course(course), pathLength(m, speed)));
}

double avoidanceUtility(const AvoidanceModel& m, double course, double speed) {
  return AvoidanceUtility(m)(course, speed);
}

AvoidanceBuild buildAvoidanceFunction(const IvPDomain& domain, const AvoidanceModel& m,
                                      double tolerance) {
  AvoidanceBuild out;
  const int ci = domain.getIndex("course"), si = domain.getIndex("speed");
  if (ci < 0 || si < 0 || domain.size() != 2) {
    out.error = "the domain must be course and speed";
    return out;
  }
  if (m.obstacle.size() < 3) {
    out.error = "no obstacle polygon";
    return out;
  }
  const int nc = static_cast<int>(domain.getVarPoints(ci));
  const int ns = static_cast<int>(domain.getVarPoints(si));
  const Convex p(m.obstacle);
  const PathModel paths(m, p, kArcStepDeg);
  const double range = paths.range();
  const double reach = pathLength(m, domain.getVal(si, ns - 1));
  if (range - reach >= m.max_util_cpa || range <= 0) {
    out.flat = true;  // out of reach at any speed, or already inside: all candidates alike
    out.level = range <= 0 ? 0 : 100;
    return out;
  }

  std::vector<double> lengths(ns);
  for (int s = 0; s < ns; ++s) lengths[s] = pathLength(m, domain.getVal(si, s));
  std::vector<std::vector<Run>> runs(nc);
  std::vector<double> u(ns);
  double lo_u = 100, hi_u = 0;
  for (int c = 0; c < nc; ++c) {
    const PathModel::Course path = paths.course(domain.getVal(ci, c));
    if (path.least >= m.max_util_cpa) {
      std::fill(u.begin(), u.end(), 100.0);
    } else {
      for (int s = 0; s < ns; ++s) u[s] = ramp(m, paths.cpa(path, lengths[s]));
    }
    lo_u = std::min(lo_u, *std::min_element(u.begin(), u.end()));
    hi_u = std::max(hi_u, *std::max_element(u.begin(), u.end()));
    runs[c] = speedRuns(u, tolerance);
  }
  if (hi_u - lo_u <= tolerance) {
    out.flat = true;
    out.level = lo_u;
    return out;
  }

  auto* map = new PDMap(domain);
  for (int c = 0; c < nc;) {
    // A band of neighbouring courses with the same runs; where their values differ (within
    // the tolerance) the band takes the lower, so no candidate is rated safer than it is.
    std::vector<Run> band = runs[c];
    int last = c;
    while (last + 1 < nc && sameRuns(runs[c], runs[last + 1], tolerance)) {
      ++last;
      for (size_t i = 0; i < band.size(); ++i) {
        const Run& q = runs[last][i];
        Run& b = band[i];
        const double v_lo = std::min(b.a * b.lo + b.b, q.a * q.lo + q.b);
        const double v_hi = std::min(b.a * b.hi + b.b, q.a * q.hi + q.b);
        b.a = b.hi > b.lo ? (v_hi - v_lo) / (b.hi - b.lo) : 0;
        b.b = v_lo - b.a * b.lo;
      }
    }
    for (const Run& run : band) {
      IvPBox box(2);
      box.setPTS(ci, c, last);
      box.setPTS(si, run.lo, run.hi);
      box.setWT(ci, 0);
      box.setWT(si, run.a);
      box.setWT(2, run.b);
      map->addBox(std::move(box));
    }
    c = last + 1;
  }
  map->updateGrid();
  out.function = new IvPFunction(map);
  return out;
}
