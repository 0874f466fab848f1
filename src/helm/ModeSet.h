// Hierarchical mode declarations (guide §6.4), evaluated at the start of each iteration.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "BehaviorFile.h"
#include "LogicCondition.h"
#include "LogicVariables.h"

class ModeSet {
 public:
  // Parses every declaration's conditions; a condition that does not parse is recorded in
  // `problems` (file:line, column) and that declaration is dropped.
  void build(const std::vector<ModeDeclaration>& decls, std::vector<FileProblem>& problems);

  // Each mode variable starts as "", then the declarations are applied in file order: a
  // declaration applies when its parent line holds (the variable equals the parent path
  // exactly) or it has none; its value, prefixed "parent:", is assigned when all its
  // conditions hold, otherwise its else-value (if any). Conditions see the mode values
  // assigned so far, so "MODE == ACTIVE" works further down the file.
  std::map<std::string, std::string> evaluate(const LogicVariables& vars) const;

  bool empty() const { return m_entries.empty(); }
  // The variables whose values the helm computes (and therefore never registers for).
  std::vector<std::string> getModeVars() const;
  // Every variable the declarations' conditions read, mode variables excluded.
  std::vector<std::string> getConditionVars() const;
  // IVPHELM_MODESET: "parent,value" per declared value and else-value, '#'-joined, with
  // "---" for the root: "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING".
  std::string getModeSetSpec() const;

 private:
  struct Entry {
    ModeDeclaration decl;
    std::vector<LogicCondition> conditions;
  };
  std::vector<Entry> m_entries;
};
