// Where the vehicle is, as the helm's buffer has it: what every transit behavior reads
// first on each iteration.
#pragma once

#include <optional>

#include "InfoBuffer.h"
#include "XYPoint.h"

// NAV_X and NAV_Y; nullopt when either is missing (no buffer, never posted, or a string).
std::optional<XYPoint> ownshipPosition(const InfoBuffer* buffer);
