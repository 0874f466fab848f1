// Text form of an IvPFunction, as the original MOOS-IvP helm writes it in BHV_IPF.
#pragma once

#include <string>

#include "IvPFunction.h"

// "H,<n>,<context>,<dim>,<pieces>,1,<pwt>,D,<domain>,G,<grid>,F,<pieces...>", specified in
// docs/ivp-function-format.md. Coefficients are written with 4 decimals and the priority
// weight with 5, as the original does, so the text is a rounded copy of the function.
// Decoding text in this form (ours or the original's) and encoding again gives the same
// text byte for byte.
std::string IvPFunctionToString(const IvPFunction& ipf);
// Returns a new function (caller owns it) or null with `error` saying what was wrong and
// where. Never throws. The function's index (updateGrid) is built.
IvPFunction* StringToIvPFunction(const std::string& str, std::string& error);
