#include "ExclusionFilter.h"

#include <algorithm>

#include "MBUtils.h"
#include "XYFormatUtils.h"

namespace {

bool addNames(std::vector<std::string>& list, const std::string& value) {
  bool any = false;
  for (const auto& part : parseString(value, ',')) {
    const std::string name = tolower(stripBlankEnds(part));
    if (name.empty()) continue;
    any = true;
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  }
  return any;
}

bool addRegion(std::vector<XYPolygon>& list, const std::string& value) {
  XYPolygon poly = string2Poly(value);
  if (poly.size() < 3 || !poly.is_convex()) return false;
  list.push_back(poly);
  return true;
}

std::string joined(const std::string& key, const std::vector<std::string>& values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ",") + key + "=" + v;
  return out;
}

}  // namespace

bool ExclusionFilter::isFilterParam(const std::string& param) {
  static const char* const kNames[] = {"match_name",   "ignore_name",   "match_type",
                                       "ignore_type",  "match_group",   "ignore_group",
                                       "match_region", "ignore_region", "strict_ignore"};
  const std::string p = tolower(stripBlankEnds(param));
  return std::any_of(std::begin(kNames), std::end(kNames), [&](const char* n) { return p == n; });
}

bool ExclusionFilter::setParam(const std::string& param, const std::string& value) {
  const std::string p = tolower(stripBlankEnds(param));
  const std::string v = stripBlankEnds(value);
  if (p == "match_name") return addNames(m_match_name, v);
  if (p == "ignore_name") return addNames(m_ignore_name, v);
  if (p == "match_type") return addNames(m_match_type, v);
  if (p == "ignore_type") return addNames(m_ignore_type, v);
  if (p == "match_group") return addNames(m_match_group, v);
  if (p == "ignore_group") return addNames(m_ignore_group, v);
  if (p == "match_region") return addRegion(m_match_region, v);
  if (p == "ignore_region") return addRegion(m_ignore_region, v);
  if (p == "strict_ignore") return setBooleanOnString(m_strict_ignore, v);
  return false;
}

bool ExclusionFilter::listPasses(const std::vector<std::string>& match,
                                 const std::vector<std::string>& ignore,
                                 const std::string& value) const {
  const std::string v = tolower(value);
  if (!match.empty() && std::find(match.begin(), match.end(), v) == match.end()) return false;
  if (ignore.empty()) return true;
  // An unknown value fails an ignore list only when strict (guide 15.2.3's table).
  if (v.empty()) return !m_strict_ignore;
  return std::find(ignore.begin(), ignore.end(), v) == ignore.end();
}

bool ExclusionFilter::namePasses(const std::string& name) const {
  return listPasses(m_match_name, m_ignore_name, name);
}

bool ExclusionFilter::typePasses(const std::string& type) const {
  return listPasses(m_match_type, m_ignore_type, type);
}

bool ExclusionFilter::groupPasses(const std::string& group) const {
  return listPasses(m_match_group, m_ignore_group, group);
}

bool ExclusionFilter::regionPasses(double x, double y) const {
  if (!m_match_region.empty() && std::none_of(m_match_region.begin(), m_match_region.end(),
                                              [&](const XYPolygon& p) { return p.contains(x, y); }))
    return false;
  return std::none_of(m_ignore_region.begin(), m_ignore_region.end(),
                      [&](const XYPolygon& p) { return p.contains(x, y); });
}

bool ExclusionFilter::passes(const ContactRecord& c) const {
  return namePasses(c.name) && typePasses(c.type) && groupPasses(c.group) && regionPasses(c.x, c.y);
}

bool ExclusionFilter::empty() const {
  return m_match_name.empty() && m_ignore_name.empty() && m_match_type.empty() &&
         m_ignore_type.empty() && m_match_group.empty() && m_ignore_group.empty() &&
         m_match_region.empty() && m_ignore_region.empty();
}

std::string ExclusionFilter::summary() const {
  std::string out;
  auto add = [&out](const std::string& part) {
    if (!part.empty()) out += (out.empty() ? "" : ",") + part;
  };
  add(joined("match_name", m_match_name));
  add(joined("ignore_name", m_ignore_name));
  add(joined("match_type", m_match_type));
  add(joined("ignore_type", m_ignore_type));
  add(joined("match_group", m_match_group));
  add(joined("ignore_group", m_ignore_group));
  for (const auto& r : m_match_region) add("match_region=" + r.get_spec_pts());
  for (const auto& r : m_ignore_region) add("ignore_region=" + r.get_spec_pts());
  return out;
}
