#include "FlipMapping.h"

#include "MBUtils.h"

namespace {

// Two values are equal as text, or as numbers when both are numbers ("1" and "1.0").
bool sameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  double x = 0, y = 0;
  return isNumber(a) && isNumber(b) && setDoubleOnString(x, a) && setDoubleOnString(y, b) && x == y;
}

}  // namespace

bool FlipMapping::configure(const std::string& line, std::string& why) {
  std::string value = line;
  const std::string part = tolower(stripBlankEnds(biteStringX(value, '=')));
  value = stripBlankEnds(value);
  if (part == "source_variable" || part == "dest_variable") {
    if (value.empty() || strContainsWhite(value))
      return why = part + " must be one MOOS variable name", false;
    (part == "source_variable" ? source_var : dest_var) = value;
  } else if (part == "source_separator" || part == "dest_separator") {
    if (value.empty()) return why = part + " must not be empty", false;
    (part == "source_separator" ? source_separator : dest_separator) = value;
  } else if (part == "filter") {
    // "certainty=1" or "type == kayak"
    const size_t eq = value.find('=');
    if (eq == std::string::npos) return why = "expected filter = field=value", false;
    const size_t after = value.compare(eq, 2, "==") == 0 ? eq + 2 : eq + 1;
    filter_field = stripBlankEnds(value.substr(0, eq));
    filter_value = stripBlankEnds(value.substr(after));
    if (filter_field.empty() || filter_value.empty())
      return why = "expected filter = field=value", false;
  } else if (part == "component") {
    const size_t arrow = value.find("->");
    const std::string from =
        arrow == std::string::npos ? "" : stripBlankEnds(value.substr(0, arrow));
    const std::string to =
        arrow == std::string::npos ? "" : stripBlankEnds(value.substr(arrow + 2));
    if (from.empty() || to.empty())
      return why = "expected component = old-field -> new-field", false;
    components.emplace_back(from, to);
  } else {
    return why = "unknown flip component '" + part +
                 "' (source_variable, dest_variable, source_separator, dest_separator, filter, "
                 "component)",
           false;
  }
  return true;
}

std::string FlipMapping::problem() const {
  if (source_var.empty()) return "flip:" + key + " has no source_variable";
  if (dest_var.empty()) return "flip:" + key + " has no dest_variable";
  if (source_var == dest_var) return "flip:" + key + " has the same source and dest variable";
  if (components.empty()) return "flip:" + key + " has no component";
  return "";
}

std::optional<std::string> FlipMapping::apply(const std::string& source_value) const {
  std::vector<std::pair<std::string, std::string>> fields;
  for (const std::string& pair : parseString(source_value, source_separator)) {
    std::string value = pair;
    const std::string field = stripBlankEnds(biteString(value, '='));
    if (!field.empty()) fields.emplace_back(field, stripBlankEnds(value));
  }
  if (!filter_field.empty()) {
    bool pass = false;
    for (const auto& [field, value] : fields)
      if (MOOSStrCmp(field, filter_field) && sameValue(value, filter_value)) pass = true;
    if (!pass) return std::nullopt;
  }
  std::string out;
  bool any = false;
  for (const auto& [field, value] : fields)
    for (const auto& [from, to] : components)
      if (MOOSStrCmp(field, from)) {
        out += (any ? dest_separator : "") + to + "=" + value;
        any = true;
      }
  if (!any) return std::nullopt;
  return out;
}

std::string FlipMapping::filterText() const {
  return filter_field.empty() ? "" : filter_field + ":" + filter_value;
}
