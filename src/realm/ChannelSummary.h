// REALMCAST_CHANNELS (users guide 68.7): how pRealm tells viewers it is there and what they
// may ask for: "node=<community>#channels=<channel>,<channel>,...," (sorted, a comma after
// each, as the original writes it). The channels are the DB's own (MOOSDB_<community>) and
// the apps of the DB_RWSUMMARY, less the command-line tools that come and go (uPokeDB,
// uQueryDB, and viewers registered with a random suffix: uXMS_N, uMAC_N): the original's
// Alpha log shows uQueryDB known to pRealm but never offered as a channel.
//
// When it is posted: at once when the list changes; unchanged, after summary_interval real
// seconds, then after ten times that, then a hundred times, and so on. That is what the
// original's logs show (posts 5, 50 and 500 s of real time after the last change at
// summary_interval 5), not the steady rate the guide's text describes.
#pragma once

#include <string>
#include <vector>

bool isRealmChannel(const std::string& app);
std::string channelsValue(const std::string& node, const std::vector<std::string>& channels);

class ChannelSummaryTimer {
 public:
  explicit ChannelSummaryTimer(double interval) : interval_(interval) {}
  void setInterval(double interval) { interval_ = interval; }
  // True if `value` should be posted at `now_real` (then call posted()).
  bool due(const std::string& value, double now_real) const;
  void posted(const std::string& value, double now_real);
  unsigned count() const { return count_; }

 private:
  double interval_;
  std::string last_value_;
  double last_post_ = -1;
  double wait_ = 0;
  unsigned count_ = 0;
};
