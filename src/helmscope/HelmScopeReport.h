// uHelmScope's screens (users guide 47.1-47.5) as text: the report (helm summary, the
// '#'-prefixed MOOSDB scope, the '@'-prefixed behavior posts), the behavior warnings, the
// life events, the hierarchical modes, and the key help. The same text goes to the terminal
// and, without colors, into the appcast.
#pragma once

#include <string>

#include "HelmScope.h"

struct HelmScopeFrame {
  std::string community;
  double now_utc = 0;  // for the seconds each behavior has spent in its state
};

std::string helmScopeReport(const HelmScope& scope, const HelmScopeFrame& frame);
std::string helmScopeHelp();
// Cuts `text` to `width` characters: "pMarineViewer" -> "pMari..iewer" (middle), or with
// `tail_mark` "name=waypt_ret+" (the end cut, a '+' after it).
std::string truncateMiddle(const std::string& text, size_t width);
std::string truncateEnd(const std::string& text, size_t width);
