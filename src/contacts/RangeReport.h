// A customized contact report (users guide 49.6.2): the contacts within a range, optionally
// of one group and type, posted to a variable of the requester's choosing whenever the list
// changes, for range_report_timeout seconds after the latest request.
#pragma once

#include <optional>
#include <string>

struct RangeReport {
  std::string var;
  double range = 0;
  std::string group;         // "" = any
  std::string type;          // "" = any
  double expires = 0;        // MOOS time
  bool refresh_due = false;  // post at the next iteration even if unchanged
  std::string last_posted;
  bool posted = false;

  // "var=CONTACTS_050, range=50, group=blueteam, type=sailboat, refresh=true": var and
  // range are required; nullopt with `error` otherwise.
  static std::optional<RangeReport> parse(const std::string& request, std::string& error);
};
