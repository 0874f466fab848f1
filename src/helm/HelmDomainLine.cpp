#include "HelmDomainLine.h"

#include <cstdlib>

#include "MBUtils.h"

bool addHelmDomainLine(IvPDomain& domain, const std::string& line, std::string& why) {
  auto fields = parseString(line, ':');
  for (auto& f : fields) f = stripBlankEnds(f);
  if (fields.size() != 4 && fields.size() != 5) {
    why = "expected name:low:high:points[:optional]";
    return false;
  }
  bool optional = false;
  if (fields.size() == 5) {
    if (tolower(fields[4]) != "optional") {
      why = "the fifth field may only be 'optional'";
      return false;
    }
    optional = true;
  }
  double low = 0;
  double high = 0;
  int points = 0;
  if (!setDoubleOnString(low, fields[1]) || !setDoubleOnString(high, fields[2]) ||
      !setIntOnString(points, fields[3]) || points < 1) {
    why = "low and high must be numbers and points a positive integer";
    return false;
  }
  if (domain.hasDomain(fields[0])) {
    why = "variable " + fields[0] + " is declared twice";
    return false;
  }
  if (!domain.addDomain(fields[0], low, high, static_cast<unsigned int>(points), optional)) {
    why = "not a valid range for " + fields[0];
    return false;
  }
  return true;
}
