// The value of a timer-script event as posted (guide 48.4): $[MACRO]s are replaced and
// arithmetic groups {<value> <op> <value>} (+ - * /, nested) are evaluated. A group is
// evaluated when it holds a macro or only numbers and operators; other braces (e.g.
// "say={hello}") are text and stay. Inside a group a macro or term that is not a number
// counts as 0.
#pragma once

#include <string>

#include "MacroExpander.h"

std::string expandScriptValue(const std::string& text, const MacroLookup& lookup);
