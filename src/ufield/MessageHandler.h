// The uFldMessageHandler engine (users guide ch. 96), free of MOOS: an incoming NODE_MESSAGE
// addressed to this node becomes a post of its variable and value, with the sending node as
// the source auxiliary, plus the configured msg_flag / bad_msg_flag posts.
//
// Invalid: the message does not parse or lacks its source, variable or value. Rejected: it is
// valid but not for this node (dest_node names others; with strict_addressing, only a
// dest_node naming this node is accepted, group addressing is not).
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "MissionFlag.h"
#include "Posting.h"

struct MessageHandlerConfig {
  std::string community;  // this node's name
  bool strict_addressing = false;
  bool aux_node_and_app = false;  // aux_info = node+app
  std::vector<MissionFlag> msg_flags;
  std::vector<MissionFlag> bad_msg_flags;
};

class MessageHandler {
 public:
  static constexpr size_t kRecentKept = 5;

  struct SourceStats {
    unsigned total = 0;
    double last_time = 0;
    std::string last_var;
    std::string last_value;
  };

  explicit MessageHandler(MessageHandlerConfig config);

  Postings handle(const std::string& spec, double now);
  // UMH_SUMMARY_MSGS, when the totals changed since the last call (and on the first call).
  Postings summary();

  unsigned total() const { return valid_ + invalid_ + rejected_; }
  unsigned valid() const { return valid_; }
  unsigned invalid() const { return invalid_; }
  unsigned rejected() const { return rejected_; }
  double lastMessageTime() const { return last_msg_time_; }
  const std::map<std::string, SourceStats>& sources() const { return sources_; }
  const std::deque<std::string>& recentValid() const { return recent_valid_; }
  const std::deque<std::string>& recentInvalid() const { return recent_invalid_; }
  const std::deque<std::string>& recentRejected() const { return recent_rejected_; }

 private:
  bool addressedHere(const class NodeMessage& m) const;
  void addFlags(const std::vector<MissionFlag>& flags, Postings& out) const;
  static void remember(std::deque<std::string>& q, const std::string& s);

  MessageHandlerConfig config_;
  unsigned valid_ = 0;
  unsigned invalid_ = 0;
  unsigned rejected_ = 0;
  double last_msg_time_ = -1;
  std::string last_summary_;
  std::map<std::string, SourceStats> sources_;
  std::deque<std::string> recent_valid_;
  std::deque<std::string> recent_invalid_;
  std::deque<std::string> recent_rejected_;
};
