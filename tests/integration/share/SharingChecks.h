// The checks every pShare transport passes between two communities (alpha sends, bravo
// receives on route localhost:<port>): a double, a string renamed, a binary, a wildcard
// share with a prefix, a caret share, a white-listed-out name that must not arrive, and a
// route added at run time with PSHARE_CMD. Each arrival keeps its type, value, source,
// community and time.
#pragma once

#include <string>
#include <vector>

#include "ShareTestSupport.h"

namespace moos::test {

std::string alphaBlock(int port);
std::string bravoBlock(int port);

// Posts PROBE in alpha until it shows up in bravo (both pShares listening and subscribed
// end to end); false if it never does within `timeout_s`.
bool waitForPath(ShareCommunity& alpha, WireTestClient& bravo_client, double timeout_s);

void checkSharing(ShareCommunity& alpha, ShareCommunity& bravo, int port);

// Prints why the whole test executable does not apply here and exits with CTest's skip
// code (77).
[[noreturn]] void skipExecutable(const std::string& why);

}  // namespace moos::test
