// The optional PLATFORM_REPORT_LOCAL of pNodeReporter (users guide 52.6): user-named
// variables, each re-reported only when its value changed and its gap has passed.
//   plat_report_input = <variable>, gap=<secs>, alias=<name>
#pragma once

#include <optional>
#include <string>
#include <vector>

class PlatformReport {
 public:
  bool addInput(const std::string& spec, std::string& why);
  bool empty() const { return m_inputs.empty(); }
  std::vector<std::string> variables() const;

  // False if no input watches `var`.
  bool onMail(const std::string& var, const std::string& value);
  // "platform=alpha,utc_time=1273510720.99,BATTERY_LEVEL=97.3,..." with the components due
  // now, or nothing if none is.
  std::optional<std::string> makeReport(const std::string& platform, double utc_time);

 private:
  struct Input {
    std::string var;
    std::string alias;
    double gap = 0;
    std::string value;
    bool changed = false;
    double last_reported = -1;
  };
  std::vector<Input> m_inputs;
};
