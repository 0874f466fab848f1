// Text form of an IvPFunction, for logs and BHV_IPF-style postings.
#pragma once

#include <string>

#include "IvPFunction.h"

// Lossless: decoding the text gives back the same domain, pieces, weights and context.
// The format is specified in docs/ivp-function-format.md.
std::string IvPFunctionToString(const IvPFunction& ipf);
// Returns a new function (caller owns it) or null with `error` saying what was wrong and
// where. Never throws.
IvPFunction* StringToIvPFunction(const std::string& str, std::string& error);
