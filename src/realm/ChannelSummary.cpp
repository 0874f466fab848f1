#include "ChannelSummary.h"

#include <cctype>

#include "MBUtils.h"

namespace {
// "uXMS_871", "uMAC_4430": a viewer's session name.
bool hasNumberSuffix(const std::string& app, const std::string& base) {
  if (!strBegins(app, base + "_") || app.size() == base.size() + 1) return false;
  for (size_t i = base.size() + 1; i < app.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(app[i]))) return false;
  return true;
}
}  // namespace

bool isRealmChannel(const std::string& app) {
  if (app.empty() || app == "uPokeDB" || app == "uQueryDB") return false;
  return !hasNumberSuffix(app, "uXMS") && !hasNumberSuffix(app, "uMAC");
}

std::string channelsValue(const std::string& node, const std::vector<std::string>& channels) {
  std::string out = "node=" + node + "#channels=";
  for (const std::string& c : channels) out += c + ",";
  return out;
}

bool ChannelSummaryTimer::due(const std::string& value, double now_real) const {
  if (last_post_ < 0 || value != last_value_) return true;
  return now_real - last_post_ >= wait_;
}

void ChannelSummaryTimer::posted(const std::string& value, double now_real) {
  wait_ = (value == last_value_ && last_post_ >= 0) ? wait_ * 10 : interval_;
  last_value_ = value;
  last_post_ = now_real;
  ++count_;
}
