// Parsers for the small objects: circles, vectors, seglrs and markers.
#include "MBUtils.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

XYCircle string_to_circle(const std::string& spec) {
  double x = 0, y = 0, rad = 0;
  bool xs = false, ys = false, rs = false;
  XYCircle c;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    bool ok = true;
    if (p.param == "x")
      ok = xs = setDoubleOnString(x, p.value);
    else if (p.param == "y")
      ok = ys = setDoubleOnString(y, p.value);
    else if (p.param == "radius" || p.param == "rad")
      ok = rs = setNonNegDoubleOnString(rad, p.value);
    else if (p.param == "pts") {
      unsigned int n = 0;
      ok = setUIntOnString(n, p.value);
      c.set_draw_vertices(n);
    } else
      ok = c.set_param(p.param, p.value);
    if (!ok) return XYCircle();
  }
  if (!xs || !ys || !rs) return XYCircle();
  c.set(x, y, rad);
  return c;
}

XYVector string_to_vector(const std::string& spec) {
  double x = 0, y = 0, ang = 0, mag = 0, xdot = 0, ydot = 0;
  bool xs = false, ys = false, angs = false, mags = false, xds = false, yds = false;
  XYVector v;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    bool ok = true;
    if (p.param == "x")
      ok = xs = setDoubleOnString(x, p.value);
    else if (p.param == "y")
      ok = ys = setDoubleOnString(y, p.value);
    else if (p.param == "ang")
      ok = angs = setDoubleOnString(ang, p.value);
    else if (p.param == "mag")
      ok = mags = setDoubleOnString(mag, p.value);
    else if (p.param == "xdot")
      ok = xds = setDoubleOnString(xdot, p.value);
    else if (p.param == "ydot")
      ok = yds = setDoubleOnString(ydot, p.value);
    else if (p.param == "head_size") {
      double h = 0;
      ok = setNonNegDoubleOnString(h, p.value);
      v.set_head_size(h);
    } else
      ok = v.set_param(p.param, p.value);
    if (!ok) return XYVector();
  }
  if (!xs || !ys) return XYVector();
  v.set_position(x, y);
  if (angs && mags)
    v.set_vector(ang, mag);
  else if (xds && yds)
    v.set_vector_xy(xdot, ydot);
  else
    return XYVector();
  return v;
}

XYSeglr string_to_seglr(const std::string& spec) {
  XYSeglr s;
  XYSegList pts;
  bool ray_set = false;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    bool ok = true;
    double d = 0;
    if (p.param == "pts")
      ok = parseVertexList(p.value, pts);
    else if (p.param == "ray") {
      ok = ray_set = setDoubleOnString(d, p.value);
      s.set_ray_angle(d);
    } else if (p.param == "ray_len") {
      ok = setNonNegDoubleOnString(d, p.value);
      s.set_ray_len(d);
    } else if (p.param == "head_size") {
      ok = setNonNegDoubleOnString(d, p.value);
      s.set_head_size(d);
    } else
      ok = s.set_param(p.param, p.value);
    if (!ok) return XYSeglr();
  }
  if (!ray_set || pts.size() == 0) return XYSeglr();
  s.set_seglist(pts);
  return s;
}

XYMarker string_to_marker(const std::string& spec) {
  XYMarker m;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    bool ok = true;
    double d = 0;
    if (p.param == "x") {
      ok = setDoubleOnString(d, p.value);
      m.set_vx(d);
    } else if (p.param == "y") {
      ok = setDoubleOnString(d, p.value);
      m.set_vy(d);
    } else if (p.param == "lat") {
      ok = setDoubleOnString(d, p.value);
      m.set_lat(d);
    } else if (p.param == "lon" || p.param == "long") {
      ok = setDoubleOnString(d, p.value);
      m.set_lon(d);
    } else if (p.param == "width") {
      ok = setNonNegDoubleOnString(d, p.value);
      m.set_width(d);
    } else if (p.param == "scale") {
      ok = setNonNegDoubleOnString(d, p.value);
      m.set_scale(d);
    } else if (p.param == "color" || p.param == "primary_color") {
      m.set_color(p.value);
    } else if (p.param == "secondary_color") {
      m.set_secondary_color(p.value);
    } else
      ok = m.set_param(p.param, p.value);
    if (!ok) return XYMarker();
  }
  if (!m.valid()) return XYMarker();
  return m;
}
