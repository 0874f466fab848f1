// The MOOS name of a viewer session. The MOOSDB refuses a name twice, and several viewers
// may watch one DB (uXMS 53.8, uMAC 90.3.1, uHelmScope 47.5), so an unaliased viewer
// registers under its program name with a random suffix: uXMS_871, uMAC_4430.
#pragma once

#include <string>
#include <vector>

// `base` + "_" + a random number in [0, max_suffix].
std::string randomSessionName(const std::string& base, int max_suffix);
// Adds --moos_name=<randomSessionName(base, max_suffix)> to a command line (argv[0] first)
// unless it names the session already: by an alias, --moos_app_name N or --moos_name=N.
void nameSessionUnlessNamed(std::vector<std::string>& args, const std::string& base,
                            int max_suffix);
