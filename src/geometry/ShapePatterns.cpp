#include "ShapePatterns.h"

#include <cmath>
#include <numbers>

#include "GeomUtils.h"

XYSegList buildLawnmower(const LawnmowerSpec& s) {
  XYSegList out;
  if (!(s.width > 0) || !(s.height > 0) || !(s.lane_width > 0)) return out;
  // Lay the rows out unrotated around the origin: for north-south rows, lanes are vertical
  // lines spaced lane_width apart across the width, starting at the west edge.
  const double across = s.rows_north_south ? s.width : s.height;
  const double along = s.rows_north_south ? s.height : s.width;
  const unsigned int lanes =
      static_cast<unsigned int>(std::floor(across / s.lane_width + 1e-9)) + 1;
  if (lanes > 100000) return out;  // a lane width far too small for the area: refuse, do not hang

  // Four candidate patterns, one per corner; keep the one starting nearest (startx,starty).
  double best = -1;
  for (int flip_across = 0; flip_across < 2; ++flip_across) {
    for (int flip_along = 0; flip_along < 2; ++flip_along) {
      XYSegList cand;
      for (unsigned int i = 0; i < lanes; ++i) {
        double a = -across / 2 + i * s.lane_width;
        if (a > across / 2) a = across / 2;
        if (flip_across) a = -a;
        double b0 = -along / 2;
        double b1 = along / 2;
        if ((i % 2 == 1) != (flip_along == 1)) std::swap(b0, b1);
        if (s.rows_north_south) {
          cand.add_vertex(a, b0);
          cand.add_vertex(a, b1);
        } else {
          cand.add_vertex(b0, a);
          cand.add_vertex(b1, a);
        }
      }
      cand.rotate(s.degs, 0, 0);
      cand.shift_horz(s.x);
      cand.shift_vert(s.y);
      const double d = distPointToPoint(cand.get_vx(0), cand.get_vy(0), s.startx, s.starty);
      if (best < 0 || d < best - 1e-9) {
        best = d;
        out = cand;
      }
    }
  }
  return out;
}

XYPolygon buildRadialPoly(double x, double y, double radius, unsigned int pts, double snap) {
  XYPolygon poly;
  if (pts < 3 || pts > 100000 || !(radius > 0)) return poly;
  for (unsigned int i = 0; i < pts; ++i) {
    double vx = 0;
    double vy = 0;
    // Clockwise from half a step east of north, as the original lays them out (its logs'
    // VIEW_POLYGONs: Delta's 8 points start at bearing 22.5, Charlie's 6 at 30).
    projectPoint(180.0 / pts + 360.0 * i / pts, radius, x, y, vx, vy);
    poly.add_vertex(vx, vy);
  }
  if (snap > 0) poly.apply_snap(snap);
  return poly;
}

XYPolygon buildEllipsePoly(double x, double y, double major, double minor, double degs,
                           unsigned int pts, double snap) {
  XYPolygon poly;
  if (pts < 4 || pts > 100000 || !(major > 0) || !(minor > 0)) return poly;
  const double a = major / 2;
  const double b = minor / 2;
  for (unsigned int i = 0; i < pts; ++i) {
    // Clockwise from the east end of the major axis.
    const double t = -2.0 * std::numbers::pi * i / pts;
    poly.add_vertex(a * std::cos(t), b * std::sin(t));
  }
  poly.rotate(degs, 0, 0);
  poly.shift_horz(x);
  poly.shift_vert(y);
  if (snap > 0) poly.apply_snap(snap);
  return poly;
}

XYSegList buildBowtie(double x, double y, double height, const std::vector<double>& widths) {
  XYSegList out;
  if (!(height > 0) || widths.empty()) return out;
  for (double w : widths)
    if (!(w > 0)) return XYSegList();
  // As the original lays it out (its Delta log's VIEW_SEGLIST): a lobe on each side of
  // (x, y), left then right, each from the inner width out along the bottom edge, to the
  // outermost width at mid height, and back in along the top; the legs between the lobes
  // cross at the centre.
  const double h = height / 2;
  const size_t n = widths.size();
  for (const double side : {-1.0, 1.0}) {
    for (size_t i = 0; i + 1 < n; ++i) out.add_vertex(x + side * widths[i], y - h);
    out.add_vertex(x + side * widths[n - 1], y);
    for (size_t i = n - 1; i-- > 0;) out.add_vertex(x + side * widths[i], y + h);
  }
  return out;
}
