// Splitting geometry spec strings into param=value pairs. Handles the standard
// "a=1, pts={...}" form (commas inside braces do not split), the guide's "{pts=...}" variant,
// and the legacy colon form "60,-40:60,-160:label,foxtrot" found in older logs.
#pragma once

#include <string>
#include <vector>

class XYSegList;

struct SpecPair {
  std::string param;  // lower case
  std::string value;
};

// Pairs of a comma-separated spec; a component without '=' gets an empty param.
std::vector<SpecPair> splitSpecPairs(const std::string& spec);

// True for the legacy colon form (colon-joined comma pairs, no '=' anywhere).
bool isLegacyColonSpec(const std::string& spec);
// Converts the legacy colon form into pairs: numeric components become a "pts" value, or
// "x"/"y" for a shape format whose first numeric pair is its centre.
std::vector<SpecPair> legacyColonSpecPairs(const std::string& spec);

// Parses "x,y[,z]:x,y[,z]:..." (optionally in braces) into vertices; false on any bad vertex.
bool parseVertexList(const std::string& pts, XYSegList& out);
