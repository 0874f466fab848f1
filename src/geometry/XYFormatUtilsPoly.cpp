#include <numbers>

#include "MBUtils.h"
#include "ShapePatterns.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

namespace {
// Shape parameters of the radial and ellipse formats; anything else must be a common property.
struct ShapeParams {
  double x = 0, y = 0, radius = 0, major = 0, minor = 0, degs = 0, rads = 0, snap = 0;
  bool rads_given = false;
  bool x_given = false, y_given = false;
  unsigned int pts = 0;
};

bool applyShapeParam(ShapeParams& sp, const SpecPair& p, bool& known) {
  known = true;
  if (p.param == "x") return sp.x_given = setDoubleOnString(sp.x, p.value);
  if (p.param == "y") return sp.y_given = setDoubleOnString(sp.y, p.value);
  if (p.param == "radius") return setPosDoubleOnString(sp.radius, p.value);
  if (p.param == "major") return setPosDoubleOnString(sp.major, p.value);
  if (p.param == "minor") return setPosDoubleOnString(sp.minor, p.value);
  if (p.param == "degs") return setDoubleOnString(sp.degs, p.value);
  if (p.param == "rads") return sp.rads_given = setDoubleOnString(sp.rads, p.value);
  if (p.param == "snap") return setNonNegDoubleOnString(sp.snap, p.value);
  if (p.param == "pts") return setUIntOnString(sp.pts, p.value);
  known = false;
  return false;
}

XYPolygon polyFromPairs(const std::vector<SpecPair>& pairs, bool require_convex) {
  std::string format;
  for (const SpecPair& p : pairs)
    if (p.param == "format") format = tolower(p.value);

  XYPolygon poly;
  XYObject props;
  if (format.empty()) {
    bool pts_given = false;
    for (const SpecPair& p : pairs) {
      if (p.param == "pts") {
        if (!parseVertexList(p.value, poly)) return XYPolygon();
        pts_given = true;
      } else if (!props.set_param(p.param, p.value)) {
        return XYPolygon();
      }
    }
    if (!pts_given) return XYPolygon();
  } else if (format == "radial" || format == "ellipse") {
    ShapeParams sp;
    for (const SpecPair& p : pairs) {
      if (p.param == "format") continue;
      bool known = false;
      const bool ok = applyShapeParam(sp, p, known);
      if (known && !ok) return XYPolygon();
      if (!known && !props.set_param(p.param, p.value)) return XYPolygon();
    }
    if (!sp.x_given || !sp.y_given) return XYPolygon();
    if (format == "radial") {
      poly = buildRadialPoly(sp.x, sp.y, sp.radius, sp.pts, sp.snap);
    } else {
      const double degs = sp.rads_given ? sp.rads * 180.0 / std::numbers::pi : sp.degs;
      poly = buildEllipsePoly(sp.x, sp.y, sp.major, sp.minor, degs, sp.pts, sp.snap);
    }
  } else {
    return XYPolygon();
  }
  if (require_convex ? !poly.is_convex() : !poly.is_simple()) return XYPolygon();
  static_cast<XYObject&>(poly) = props;
  return poly;
}

XYPolygon parsePoly(const std::string& spec, bool require_convex) {
  const std::string s = stripBlankEnds(spec);
  if (s.empty()) return XYPolygon();
  if (isLegacyColonSpec(s)) return polyFromPairs(legacyColonSpecPairs(s), require_convex);
  // The older "radial:: x=..,y=.." / "ellipse:: .." form (guide Listing 26.12, Delta's
  // loiter polygon) names the format before a double colon.
  const std::string::size_type dc = s.find("::");
  if (dc != std::string::npos) {
    const std::string format = tolower(stripBlankEnds(s.substr(0, dc)));
    if (format == "radial" || format == "ellipse")
      return polyFromPairs(splitSpecPairs("format=" + format + "," + s.substr(dc + 2)),
                           require_convex);
  }
  return polyFromPairs(splitSpecPairs(s), require_convex);
}
}  // namespace

XYPolygon string_to_poly(const std::string& spec) { return parsePoly(spec, true); }
XYPolygon string_to_poly_general(const std::string& spec) { return parsePoly(spec, false); }
