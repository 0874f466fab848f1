// The port a viewer (pMarineViewer, alogview, uMACView) serves its page on, read from the
// line it prints at start-up, "<program>: serving http://127.0.0.1:<port>/" (tests start
// them with http_port = 0, so the kernel picks the port).
#pragma once

#include <optional>
#include <regex>
#include <string>

namespace moos::test {

// Nothing until the line has been printed.
inline std::optional<int> servedPort(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(R"(serving http://[0-9.]+:(\d+)/)")))
    return std::nullopt;
  return std::stoi(m[1]);
}

}  // namespace moos::test
