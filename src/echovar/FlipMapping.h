// A flip (users guide 57.2.2): a string of `field=value` pairs on the source variable is
// re-posted on the destination variable with only the mapped fields, each renamed, e.g.
//   ALPHA = "xpos=23, ypos=-49, depth=20, age=19.3, certainty=1"
//   BRAVO = "x=23,y=-49"   (components xpos -> x, ypos -> y; filter certainty=1)
// Field names match without regard to case (the guide's Alpha example filters
// NODE_REPORT_LOCAL's TYPE=kayak with `type == kayak`); the output keeps the source's
// field order and joins the pairs with dest_separator alone.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

struct FlipMapping {
  std::string key;
  std::string source_var;
  std::string dest_var;
  std::string source_separator = ",";
  std::string dest_separator = ",";
  std::string filter_field;  // empty: no filter
  std::string filter_value;
  std::vector<std::pair<std::string, std::string>> components;  // old field -> new field

  // One `flip:<key> = <component> = <value>` line; false with `why` on a bad one.
  bool configure(const std::string& line, std::string& why);
  // What a usable flip lacks, or "" (source and destination given and different, and at
  // least one component).
  std::string problem() const;
  // The destination value for a source value; nothing if the filter fails or no mapped
  // field is present.
  std::optional<std::string> apply(const std::string& source_value) const;
  std::string filterText() const;  // "type:kayak", "" without a filter
};
