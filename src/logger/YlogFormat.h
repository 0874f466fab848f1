// The .ylog line of a MOOS_DEBUG or MOOS_SYSTEM message (essentials.md §4.8): time since
// start (7 significant digits, width 10), variable and source (width 20), the value with its
// newlines removed (width 20), all left-aligned and each followed by a blank.
#pragma once

#include <string>

#include "MOOSMsg.h"

void appendYlogEntry(std::string& out, double time_since_start, const CMOOSMsg& msg);
