// How a MOOS value is shown to a person by the scoping tools (uXMS, uPokeDB): strings in
// double quotes (line breaks and other control characters escaped, so a value keeps to its
// line), doubles bare without trailing zeros, binary data as its size. One rule, so
// the two tools always agree on what a value looks like.
#pragma once

#include <string>

#include "MOOSMsg.h"

// The text shown for a variable that was never written.
inline constexpr const char* kVirginText = "n/a";

std::string valueText(const CMOOSMsg& msg);
// A string value's text without the quotes: "\n", "\t", "\r" for those, "?" for other
// control characters.
std::string printableText(const std::string& text);
std::string doubleText(double value);
// A time in seconds with two decimals ("22.58"); negative times are unknown: kVirginText.
std::string timeText(double seconds);
