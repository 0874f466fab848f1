// Glob matching as the MOOSDB uses it for wildcard subscriptions: '*' matches any run of
// characters (including none), '?' exactly one, everything else itself (case-sensitive).
// The whole text must match.
#pragma once

#include <string>
#include <string_view>

bool wildcardMatch(std::string_view pattern, std::string_view text);
bool hasWildcard(std::string_view pattern);

// The original library's name for the same test.
inline bool MOOSWildCmp(const std::string& pattern, const std::string& text) {
  return wildcardMatch(pattern, text);
}
