#include "SpecPairs.h"

#include <cmath>

#include "MBUtils.h"
#include "XYSegList.h"

namespace {
std::string stripBraces(const std::string& s) {
  std::string t = stripBlankEnds(s);
  if (t.size() >= 2 && t.front() == '{' && t.back() == '}')
    t = stripBlankEnds(t.substr(1, t.size() - 2));
  return t;
}
}  // namespace

std::vector<SpecPair> splitSpecPairs(const std::string& spec) {
  std::vector<SpecPair> pairs;
  for (const std::string& raw : parseStringQ(spec, ',')) {
    std::string comp = stripBlankEnds(raw);
    if (comp.empty()) continue;
    // The guide also writes "{pts=60,-40:...}" with the braces around the whole pair.
    if (comp.front() == '{' && comp.find('=') != std::string::npos) comp = stripBraces(comp);
    if (comp.find('=') == std::string::npos) {
      pairs.push_back({"", comp});
      continue;
    }
    std::string rest = comp;
    const std::string param = tolower(biteStringX(rest, '='));
    pairs.push_back({param, stripBraces(rest)});
  }
  return pairs;
}

bool isLegacyColonSpec(const std::string& spec) {
  return spec.find(':') != std::string::npos && spec.find('=') == std::string::npos &&
         spec.find('{') == std::string::npos;
}

std::vector<SpecPair> legacyColonSpecPairs(const std::string& spec) {
  std::vector<SpecPair> pairs;
  std::vector<std::string> numeric;
  bool has_format = false;
  for (const std::string& raw : parseString(spec, ':')) {
    std::string comp = stripBlankEnds(raw);
    if (comp.empty()) continue;
    std::string rest = comp;
    const std::string head = biteStringX(rest, ',');
    if (isNumber(head)) {
      numeric.push_back(comp);
    } else {
      if (tolower(head) == "format") has_format = true;
      pairs.push_back({tolower(head), rest});
    }
  }
  if (has_format && !numeric.empty()) {
    std::string rest = numeric.front();
    pairs.push_back({"x", biteStringX(rest, ',')});
    pairs.push_back({"y", biteStringX(rest, ',')});
  } else if (!numeric.empty()) {
    std::string pts;
    for (const std::string& n : numeric) pts += (pts.empty() ? "" : ":") + n;
    pairs.push_back({"pts", pts});
  }
  return pairs;
}

bool parseVertexList(const std::string& pts, XYSegList& out) {
  const std::string body = stripBraces(pts);
  if (body.empty()) return false;
  for (const std::string& vertex : parseString(body, ':')) {
    if (stripBlankEnds(vertex).empty()) continue;
    std::vector<std::string> nums = parseString(vertex, ',');
    if (nums.size() < 2 || nums.size() > 3) return false;
    double v[3] = {0, 0, 0};
    for (size_t i = 0; i < nums.size(); ++i)
      if (!setDoubleOnString(v[i], nums[i]) || !std::isfinite(v[i])) return false;
    out.add_vertex(v[0], v[1], v[2]);
  }
  return out.size() > 0;
}
