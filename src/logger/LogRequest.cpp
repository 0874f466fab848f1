#include "LogRequest.h"

#include <algorithm>
#include <cstdlib>

#include "MBUtils.h"

std::optional<LogRequest> parseLogRequest(const std::string& value, std::string& why) {
  const std::string text = removeWhite(value);
  const size_t at = text.find('@');
  LogRequest request;
  request.var = text.substr(0, at);
  if (request.var.empty()) {
    why = "expected VAR [@ PERIOD] [NOSYNC]";
    return std::nullopt;
  }
  if (at == std::string::npos) return request;
  const std::string rest = text.substr(at + 1);
  const std::string period = rest.substr(0, rest.find(','));
  request.period = std::max(0.0, std::atof(period.c_str()));
  request.sync = rest.find("NOSYNC") == std::string::npos;
  request.monitor = rest.find("MONITOR") != std::string::npos;
  return request;
}
