// Where the vehicle is, as the helm's buffer has it: what every transit behavior reads
// first on each iteration.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "InfoBuffer.h"
#include "XYPoint.h"

// NAV_X and NAV_Y; nullopt when either is missing (no buffer, never posted, or a string).
std::optional<XYPoint> ownshipPosition(const InfoBuffer* buffer);

// The same; when it is missing `warn` gets the transit behaviors' warning, "No ownship X/Y
// info in info_buffer." (a behavior passes its postWMessage).
std::optional<XYPoint> ownshipPosition(const InfoBuffer* buffer,
                                       const std::function<void(const std::string&)>& warn);
