// The MOOS name of a viewer session. The MOOSDB refuses a name twice, and several viewers
// may watch one DB (uXMS 53.8, uMAC 90.3.1), so an unaliased viewer registers under its
// program name with a random suffix: uXMS_871, uMAC_4430.
#pragma once

#include <string>

// `base` + "_" + a random number in [0, max_suffix].
std::string randomSessionName(const std::string& base, int max_suffix);
