#include "MessageHandler.h"

#include "MBUtils.h"
#include "MacroExpander.h"
#include "NodeMessage.h"

MessageHandler::MessageHandler(MessageHandlerConfig config) : config_(std::move(config)) {}

void MessageHandler::remember(std::deque<std::string>& q, const std::string& s) {
  q.push_back(s);
  while (q.size() > kRecentKept) q.pop_front();
}

bool MessageHandler::addressedHere(const NodeMessage& m) const {
  for (const std::string& n : m.destNodes())
    if (MOOSStrCmp(n, config_.community) || (!config_.strict_addressing && MOOSStrCmp(n, "all")))
      return true;
  // This node's group is not known here: a group address is taken on trust, as uFldNodeComms
  // already chose the group's members.
  return !config_.strict_addressing && !m.getDestGroup().empty();
}

void MessageHandler::addFlags(const std::vector<MissionFlag>& flags, Postings& out) const {
  const MacroLookup lookup = [this](const std::string& name) -> std::optional<std::string> {
    if (name == "CTR") return uintToString(total());
    if (name == "GOOD_CTR") return uintToString(valid_);
    if (name == "BAD_CTR") return uintToString(invalid_ + rejected_);
    return std::nullopt;
  };
  for (const MissionFlag& f : flags) {
    const std::string value = expandMacros(f.value, lookup);
    if (auto d = f.numberValue(value))
      out.push_back(Posting::number(f.var, *d));
    else
      out.push_back(Posting::text(f.var, value));
  }
}

Postings MessageHandler::handle(const std::string& spec, double now) {
  Postings out;
  last_msg_time_ = now;
  const std::optional<NodeMessage> msg = parseNodeMessage(spec);
  if (!msg || !msg->valid()) {
    ++invalid_;
    remember(recent_invalid_, spec);
    return out;
  }
  if (!addressedHere(*msg)) {
    ++rejected_;
    remember(recent_rejected_, spec);
    addFlags(config_.bad_msg_flags, out);
    return out;
  }
  ++valid_;
  remember(recent_valid_, spec);
  std::string aux = msg->getSourceNode();
  if (config_.aux_node_and_app && !msg->getSourceApp().empty()) aux += ":" + msg->getSourceApp();
  if (msg->isDouble())
    out.push_back(Posting::number(msg->getVarName(), msg->getDoubleVal(), aux));
  else
    out.push_back(Posting::text(msg->getVarName(), msg->getStringVal(), aux));

  SourceStats& s = sources_[msg->getSourceNode()];
  ++s.total;
  s.last_time = now;
  s.last_var = msg->getVarName();
  s.last_value = msg->isDouble() ? doubleToStringX(msg->getDoubleVal(), 8) : msg->getStringVal();
  addFlags(config_.msg_flags, out);
  return out;
}

Postings MessageHandler::summary() {
  const std::string s = "total=" + uintToString(total()) + ",valid=" + uintToString(valid_) +
                        ",rejected=" + uintToString(invalid_ + rejected_);
  if (s == last_summary_) return {};
  last_summary_ = s;
  return {Posting::text("UMH_SUMMARY_MSGS", s)};
}
