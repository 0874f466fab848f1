// Evaluation of nsplug's `#ifdef`/`#elseifdef` and `#ifndef` conditions (essentials.md
// §2.3.1). Macro references inside a condition are not expanded: names are compared as
// written.
#pragma once

#include <string>

#include "MacroTable.h"

struct IfdefCondition {
  bool value = false;
  // Both `||` and `&&` appeared; such a line evaluates to false (or aborts with --strict).
  bool mixed_logic = false;
};

// `NAME`, `NAME VALUE`, joined by `||` or by `&&` (never both, no parentheses).
IfdefCondition evaluateIfdef(const std::string& condition, const MacroTable& macros);

// True iff `names` (space-separated) is not empty and none of the names has a value.
bool evaluateIfndef(const std::string& names, const MacroTable& macros);
