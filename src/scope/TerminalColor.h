// The few terminal colors uXMS lines may be drawn in (users guide 53.4.2), as ANSI escapes.
#pragma once

#include <optional>
#include <string>
#include <vector>

inline constexpr const char* kColorReset = "\033[0m";

// "red", "green", "blue", "cyan", "magenta" (any case) -> the escape; nothing otherwise.
std::optional<std::string> colorCode(const std::string& name);
// The color names in the order --colorany hands them out.
const std::vector<std::string>& colorNames();
