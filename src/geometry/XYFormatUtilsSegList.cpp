#include "MBUtils.h"
#include "ShapePatterns.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

namespace {
XYSegList lawnmowerFromPairs(const std::vector<SpecPair>& pairs) {
  LawnmowerSpec lm;
  XYObject props;
  bool rads_given = false;
  double rads = 0;
  for (const SpecPair& p : pairs) {
    bool ok = true;
    if (p.param == "format") continue;
    if (p.param == "x")
      ok = setDoubleOnString(lm.x, p.value);
    else if (p.param == "y")
      ok = setDoubleOnString(lm.y, p.value);
    else if (p.param == "width")
      ok = setPosDoubleOnString(lm.width, p.value);
    else if (p.param == "height")
      ok = setPosDoubleOnString(lm.height, p.value);
    else if (p.param == "lane_width")
      ok = setPosDoubleOnString(lm.lane_width, p.value);
    else if (p.param == "startx")
      ok = setDoubleOnString(lm.startx, p.value);
    else if (p.param == "starty")
      ok = setDoubleOnString(lm.starty, p.value);
    else if (p.param == "degs")
      ok = setDoubleOnString(lm.degs, p.value);
    else if (p.param == "rads")
      ok = rads_given = setDoubleOnString(rads, p.value);
    else if (p.param == "rows") {
      const std::string v = tolower(p.value);
      if (v == "north-south" || v == "ns")
        lm.rows_north_south = true;
      else if (v == "east-west" || v == "ew")
        lm.rows_north_south = false;
      else
        ok = false;
    }
    // vname is what pMarineViewer's mouse context adds (guide 18.7); it names no property.
    else if (p.param == "vname")
      continue;
    else
      ok = props.set_param(p.param, p.value);
    if (!ok) return XYSegList();
  }
  // Both given: the guide says rads wins.
  if (rads_given) lm.degs = rads * 180.0 / 3.14159265358979323846;
  XYSegList out = buildLawnmower(lm);
  if (out.size() > 0) static_cast<XYObject&>(out) = props;
  return out;
}
XYSegList bowtieFromPairs(const std::vector<SpecPair>& pairs) {
  double x = 0, y = 0, height = 0;
  double wid[3] = {0, 0, 0};
  bool wid_given[3] = {false, false, false};
  XYObject props;
  for (const SpecPair& p : pairs) {
    bool ok = true;
    if (p.param == "format" || p.param == "vname") continue;
    if (p.param == "x")
      ok = setDoubleOnString(x, p.value);
    else if (p.param == "y")
      ok = setDoubleOnString(y, p.value);
    else if (p.param == "height")
      ok = setPosDoubleOnString(height, p.value);
    else if (p.param.size() == 4 && p.param.compare(0, 3, "wid") == 0 && p.param[3] >= '1' &&
             p.param[3] <= '3') {
      const int i = p.param[3] - '1';
      ok = wid_given[i] = setPosDoubleOnString(wid[i], p.value);
    } else {
      ok = props.set_param(p.param, p.value);
    }
    if (!ok) return XYSegList();
  }
  std::vector<double> widths;
  for (int i = 0; i < 3; ++i)
    if (wid_given[i]) widths.push_back(wid[i]);
  XYSegList out = buildBowtie(x, y, height, widths);
  if (out.size() > 0) static_cast<XYObject&>(out) = props;
  return out;
}
}  // namespace

XYSegList string_to_seglist(const std::string& spec) {
  const std::string s = stripBlankEnds(spec);
  XYSegList out;
  if (s.empty()) return out;
  // "60,-40:60,-160:..." with no names at all.
  if (s.find('=') == std::string::npos && s.find('{') == std::string::npos) {
    std::vector<SpecPair> pairs =
        legacyColonSpecPairs(s.find(':') != std::string::npos ? s : s + ":");
    XYObject props;
    for (const SpecPair& p : pairs) {
      if (p.param == "pts") {
        if (!parseVertexList(p.value, out)) return XYSegList();
      } else if (!props.set_param(p.param, p.value)) {
        return XYSegList();
      }
    }
    if (out.size() > 0) static_cast<XYObject&>(out) = props;
    return out;
  }
  const std::vector<SpecPair> pairs = splitSpecPairs(s);
  for (const SpecPair& p : pairs)
    if (p.param == "format") {
      if (tolower(p.value) == "lawnmower") return lawnmowerFromPairs(pairs);
      if (tolower(p.value) == "bowtie") return bowtieFromPairs(pairs);
      return XYSegList();
    }
  bool pts_given = false;
  for (const SpecPair& p : pairs) {
    if (p.param == "pts") {
      if (!parseVertexList(p.value, out)) return XYSegList();
      pts_given = true;
    } else if (p.param == "vname") {
      continue;
    } else if (!out.set_param(p.param, p.value)) {
      return XYSegList();
    }
  }
  if (!pts_given) return XYSegList();
  return out;
}
