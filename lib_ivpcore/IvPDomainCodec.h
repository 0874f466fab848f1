// Text form of an IvPDomain, as the helm posts it and the function string embeds it.
#pragma once

#include <string>

#include "IvPDomain.h"

// "course,0,359,360:speed,0,4,41" - one name,low,high,points group per variable, joined by
// ':'; an optional variable carries a fifth field "opt". See docs/ivp-function-format.md.
std::string IvPDomainToString(const IvPDomain& domain);
// Parses the form above. On failure returns false with `error` naming the offending group;
// `domain` is then left empty.
bool StringToIvPDomain(const std::string& str, IvPDomain& domain, std::string& error);
