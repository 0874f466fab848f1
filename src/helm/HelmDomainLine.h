// The helm's `domain = name:low:high:points[:optional]` configuration lines (guide §5.4).
#pragma once

#include <string>

#include "IvPDomain.h"

// Adds the variable one line declares. False with `why` set for a malformed line, a bad
// range or point count, or a name already in the domain.
bool addHelmDomainLine(IvPDomain& domain, const std::string& line, std::string& why);
