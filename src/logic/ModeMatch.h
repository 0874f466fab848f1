// The `==` relation of logic conditions on hierarchical mode strings.
#pragma once

#include <string>

// True when the colon-separated components of one side form a contiguous, ordered run of
// the other side's components: "Alpha:Echo:Sierra" matches "Echo:Sierra" and "Alpha" but
// not "Alpha:Sierra". Components compare case-insensitively, like every string relation.
bool modeMatch(const std::string& a, const std::string& b);
