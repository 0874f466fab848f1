// The contents of one or more .bhv files, as read, before any behavior is built.
#pragma once

#include <string>
#include <vector>

// Where something came from, for messages of the original's form "alpha.bhv: Line 61: ..."
// (guide §7.2.3), which users of the original look for on BHV_ERROR and in the appcast.
struct SourceLine {
  std::string file;
  int line = 0;
  std::string where() const { return file + ": Line " + std::to_string(line); }
};

struct FileProblem {
  SourceLine at;
  std::string message;
  std::string describe() const { return at.where() + ": " + message; }
};

// `initialize VAR = value`; deferred for `initialize_`, which only fills in a variable
// nothing else has set.
struct Initialization {
  std::string var;
  std::string value;
  bool deferred = false;
  SourceLine at;
};

struct BehaviorParam {
  std::string param;  // as written; parameter names are matched case-insensitively
  std::string value;
  SourceLine at;
};

// `Behavior = <type> { ... }`
struct BehaviorSpec {
  std::string type;
  std::vector<BehaviorParam> params;
  SourceLine at;
};

struct ConditionLine {
  std::string text;
  SourceLine at;
};

// `set <var> = <value> { [<var> = <parent>] <conditions...> } [<else-value>]`
struct ModeDeclaration {
  std::string var;
  std::string value;
  std::string parent;  // empty: a root-level mode
  std::vector<ConditionLine> conditions;
  std::string else_value;
  SourceLine at;
};

struct BehaviorFile {
  std::vector<std::string> files;  // every file read, in order
  std::vector<Initialization> initializations;
  std::vector<BehaviorSpec> behaviors;
  std::vector<ModeDeclaration> modes;
  std::vector<FileProblem> problems;
  bool ok() const { return problems.empty(); }
};
