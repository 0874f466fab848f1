#include "RangeReport.h"

#include "MBUtils.h"

std::optional<RangeReport> RangeReport::parse(const std::string& request, std::string& error) {
  RangeReport r;
  bool have_range = false;
  for (const auto& part : parseString(request, ',')) {
    std::string value = part;
    const std::string key = tolower(stripBlankEnds(biteStringX(value, '=')));
    value = stripBlankEnds(value);
    if (key == "var" && !value.empty() && !strContainsWhite(value)) {
      r.var = value;
    } else if (key == "range" && setNonNegDoubleOnString(r.range, value)) {
      have_range = true;
    } else if (key == "group") {
      r.group = value;
    } else if (key == "type") {
      r.type = value;
    } else if (key == "refresh" && isBoolean(value)) {
      r.refresh_due = tolower(value) == "true";
    } else {
      error = "bad BCM_REPORT_REQUEST component: " + part;
      return std::nullopt;
    }
  }
  if (r.var.empty() || !have_range) {
    error = "BCM_REPORT_REQUEST needs var= and range=: " + request;
    return std::nullopt;
  }
  return r;
}
