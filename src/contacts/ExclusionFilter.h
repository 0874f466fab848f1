// The exclusion filter of contacts (users guide 15.2, 49.5): match and ignore lists of
// names, types and groups, match and ignore regions (convex polygons), and strict_ignore.
// The contact manager holds one globally and one per alert; every contact behavior holds
// one of its own.
#pragma once

#include <string>
#include <vector>

#include "ContactRecord.h"
#include "XYPolygon.h"

class ExclusionFilter {
 public:
  // match_name, ignore_name, match_type, ignore_type, match_group, ignore_group (comma
  // lists, repeatable, case-insensitive), match_region, ignore_region (a convex polygon
  // spec), strict_ignore (bool). False when `param` is none of them or the value is bad.
  bool setParam(const std::string& param, const std::string& value);
  static bool isFilterParam(const std::string& param);

  // Name, type, group and region all pass.
  bool passes(const ContactRecord& contact) const;
  // One component at a time (a spawned behavior re-checks group, type and region only,
  // guide 15.2.4).
  bool namePasses(const std::string& name) const;
  bool typePasses(const std::string& type) const;
  bool groupPasses(const std::string& group) const;
  bool regionPasses(double x, double y) const;

  bool empty() const;
  bool strictIgnore() const { return m_strict_ignore; }
  // "match_type=kayak,ignore_group=red,..." of what is set ("" when nothing).
  std::string summary() const;

 private:
  bool listPasses(const std::vector<std::string>& match, const std::vector<std::string>& ignore,
                  const std::string& value) const;

  std::vector<std::string> m_match_name, m_ignore_name;
  std::vector<std::string> m_match_type, m_ignore_type;
  std::vector<std::string> m_match_group, m_ignore_group;
  std::vector<XYPolygon> m_match_region, m_ignore_region;
  bool m_strict_ignore = true;
};
