#include "ModeSet.h"

#include <algorithm>

#include "MBUtils.h"

namespace {

// The buffer as the declarations see it mid-evaluation: mode variables hold the values
// assigned so far this iteration, everything else comes from the buffer.
class ModeOverlay : public LogicVariables {
 public:
  ModeOverlay(const LogicVariables& base, const std::map<std::string, std::string>& modes)
      : m_base(base), m_modes(modes) {}
  std::optional<LogicValue> lookup(const std::string& name) const override {
    auto it = m_modes.find(name);
    if (it != m_modes.end()) return LogicValue(it->second);
    return m_base.lookup(name);
  }

 private:
  const LogicVariables& m_base;
  const std::map<std::string, std::string>& m_modes;
};

}  // namespace

void ModeSet::build(const std::vector<ModeDeclaration>& decls, std::vector<FileProblem>& problems) {
  m_entries.clear();
  for (const auto& decl : decls) {
    Entry entry{decl, {}};
    bool ok = true;
    for (const auto& line : decl.conditions) {
      auto parsed = LogicCondition::parse(line.text);
      if (!parsed.ok()) {
        problems.push_back(FileProblem{
            line.at, "bad mode condition '" + line.text + "': " + parsed.error.describe()});
        ok = false;
        continue;
      }
      entry.conditions.push_back(*parsed.condition);
    }
    if (ok) m_entries.push_back(std::move(entry));
  }
}

std::map<std::string, std::string> ModeSet::evaluate(const LogicVariables& vars) const {
  std::map<std::string, std::string> modes;
  for (const auto& e : m_entries) modes[e.decl.var] = "";
  const ModeOverlay view(vars, modes);
  for (const auto& e : m_entries) {
    std::string& mode = modes[e.decl.var];
    if (!e.decl.parent.empty() && !MOOSStrCmp(mode, e.decl.parent)) continue;
    const std::string prefix = e.decl.parent.empty() ? "" : mode + ":";
    const bool all = std::all_of(e.conditions.begin(), e.conditions.end(),
                                 [&](const LogicCondition& c) { return c.evaluate(view); });
    if (all) {
      mode = prefix + e.decl.value;
    } else if (!e.decl.else_value.empty()) {
      mode = prefix + e.decl.else_value;
    }
  }
  return modes;
}

std::vector<std::string> ModeSet::getModeVars() const {
  std::vector<std::string> names;
  for (const auto& e : m_entries) addUnique(names, e.decl.var);
  return names;
}

std::vector<std::string> ModeSet::getConditionVars() const {
  const auto mode_vars = getModeVars();
  std::vector<std::string> names;
  for (const auto& e : m_entries)
    for (const auto& c : e.conditions)
      for (const auto& name : c.getVarNames())
        if (std::find(mode_vars.begin(), mode_vars.end(), name) == mode_vars.end())
          addUnique(names, name);
  return names;
}

std::string ModeSet::getModeSetSpec() const {
  std::string spec;
  auto add = [&spec](const std::string& parent, const std::string& value) {
    if (!spec.empty()) spec += "#";
    spec += (parent.empty() ? "---" : parent) + "," + value;
  };
  for (const auto& e : m_entries) {
    add(e.decl.parent, e.decl.value);
    if (!e.decl.else_value.empty()) add(e.decl.parent, e.decl.else_value);
  }
  return spec;
}
