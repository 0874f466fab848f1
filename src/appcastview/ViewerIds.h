// The one-character IDs uMAC gives nodes and apps as it discovers them (users guide 90.3.1):
// the n-th one listed gets the n-th character of a fixed alphabet. The alphabet leaves out
// the characters that are commands (e h n p r u and space), so typing an ID never switches a
// mode. Beyond the alphabet's 56 characters a row has no ID and cannot be picked by key.
#pragma once

#include <cstddef>
#include <optional>

std::optional<char> viewerId(size_t index);
std::optional<size_t> viewerIndex(char id);
