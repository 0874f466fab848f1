// The body of uXMS's report for each content mode (users guide 53.2-53.6):
//
//   VarName  (S)ource  (T)ime  (C)  VarValue (SCOPING:EVENTS)
//   -------  --------  ------  ---  ---------------------------
//   NAV_X    uSim      12.41        0
//   DEPLOY   pHelmIvP  7.77         "false"
//
// A column that is switched off keeps its short header and blank cells; string values are
// quoted, cut with "..." when truncation is on, split over lines when wrapping is on.
// History lines show the fold count before the value: "(13) 114".
#pragma once

#include <string>

#include "Scope.h"

// `now` is MOOS time (for the ages in the processes table). Without colors the text has no
// escape codes (for the published appcast, which other programs render).
std::string scopeReport(const Scope& scope, double now, bool with_colors = true);

// The one-line text of a value as the report shows it (before wrapping).
std::string shownValue(const CMOOSMsg& msg, const ScopeSettings& settings);
