// The body of pHelmIvP's appcast, line by line, laid out as the original's (the sample in
// ../shared/spec/original-samples/pHelmIvP.txt): the helm overview, the decision, the
// behaviors by state, and the latest post to each variable by a behavior.
#pragma once

#include <string>
#include <vector>

#include "HelmStatus.h"

// A MALCONFIG helm shows the banner of guide §7.2.2 instead (its configuration problems are
// the appcast's configuration warnings).
std::vector<std::string> helmReportLines(const HelmStatus& status, bool malconfig);
