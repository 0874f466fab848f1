// $[MACRO] expansion in flags and report columns (guide ch. 67.3.5). The guide writes the
// same macros as ${MACRO} too, so both forms are expanded.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

// The value of a macro, or nullopt when it has none (yet).
using MacroLookup = std::function<std::optional<std::string>(const std::string& name)>;

// Replaces every $[NAME] and ${NAME} that `lookup` knows. Unknown macros stay as written,
// so a report shows which value never arrived.
std::string expandMacros(const std::string& text, const MacroLookup& lookup);

// The names of the macros in `text`, in order, unique.
std::vector<std::string> macroNames(const std::string& text);
