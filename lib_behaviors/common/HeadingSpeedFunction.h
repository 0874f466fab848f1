// The course x speed function of a behavior that wants one heading at one speed (FixedTurn,
// ZigZag, LegRun): the transit behaviors' course and speed peaks, coupled.
#pragma once

#include <string>

#include "IvPDomain.h"
#include "IvPFunction.h"

// Null, with the ZAICs' reasons in `warnings`, if `domain` lacks course or speed.
IvPFunction* headingSpeedFunction(const IvPDomain& domain, double heading, double speed,
                                  std::string& warnings, double course_pct = 50);
