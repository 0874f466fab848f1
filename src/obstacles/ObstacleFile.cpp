#include "ObstacleFile.h"

#include <sstream>

#include "MBUtils.h"
#include "XYFormatUtils.h"

ObstacleFileResult parseObstacleFile(const std::string& text) {
  ObstacleFileResult out;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto refuse = [&](const std::string& why) {
    out.errors.push_back("line " + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    line = stripBlankEnds(line);
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line_no == 1) out.field.command = stripBlankEnds(line.substr(1));
      continue;
    }
    if (strBegins(line, "//")) continue;
    std::string value = line;
    const std::string param = tolower(biteStringX(value, '='));
    if (param == "poly" || param == "polygon") {
      auto spec = parseObstacleSpec(value);
      if (!spec)
        refuse("not a convex polygon: " + value);
      else
        out.field.obstacles.push_back(*spec);
    } else if (param == "region") {
      out.field.region = string_to_poly(value);
      if (out.field.region.size() < 3) refuse("the region is not a convex polygon: " + value);
    } else if (param == "min_range" || param == "min_size" || param == "max_size") {
      double d = 0;
      if (!setNonNegDoubleOnString(d, value)) {
        refuse(param + " is not a number >= 0: " + value);
        continue;
      }
      (param == "min_range"  ? out.field.min_range
       : param == "min_size" ? out.field.min_size
                             : out.field.max_size) = d;
    } else {
      refuse("unknown line: " + line);
    }
  }
  return out;
}

std::string obstacleFileText(const ObstacleField& field, int precision) {
  std::string s;
  if (!field.command.empty()) s += "# " + field.command + "\n";
  if (field.region.size() >= 3) s += "region    = " + field.region.get_spec_pts(precision) + "\n";
  s += "min_range = " + doubleToStringX(field.min_range, precision) + "\n";
  s += "min_size  = " + doubleToStringX(field.min_size, precision) + "\n";
  s += "max_size  = " + doubleToStringX(field.max_size, precision) + "\n";
  for (const ObstacleSpec& o : field.obstacles) s += "poly = " + o.spec(precision) + "\n";
  return s;
}
