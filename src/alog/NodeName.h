// The node (vehicle) a log belongs to, as the original tools find it: the MOOSDB posts under
// the source "MOOSDB_<node>".
#pragma once

#include <optional>
#include <string>
#include <string_view>

class AlogReader;

// "MOOSDB_alpha" -> "alpha"; nothing for any other source.
std::optional<std::string> nodeNameOfSource(std::string_view src);

// The node of the first entry posted by a MOOSDB, read from `reader` (which is left past it);
// nothing when no such entry exists.
std::optional<std::string> findNodeName(AlogReader& reader);
