#include "UFldMessageHandler.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"

namespace {
ParamTable::Handler flag(std::vector<MissionFlag>& target) {
  return [&target](const std::string& v, std::string& why) {
    auto f = MissionFlag::parse(v);
    if (!f) return why = "expected VAR=value", false;
    target.push_back(*f);
    return true;
  };
}
}  // namespace

UFldMessageHandler::UFldMessageHandler() {
  SetAppSynopsis(
      "The uFldMessageHandler tool is used for handling incoming messages from other nodes. The "
      "message is a string that contains the source and destination of the message as well as "
      "the MOOS variable and value. This app simply posts to the local MOOSDB the "
      "variable-value pair contents of the message.");
  Params()
      .add("strict_addressing", m_config.strict_addressing,
           "only messages whose dest_node names this node (no group addressing)")
      .add("appcast_trunc_msg", m_appcast_trunc_msg,
           "characters of each message shown in the appcast (0: no truncation)")
      .add("msg_flag", "VAR=value", "",
           "posted for each message posted ($[CTR], $[GOOD_CTR], "
           "$[BAD_CTR] expand)",
           flag(m_config.msg_flags), true)
      .add("bad_msg_flag", "VAR=value", "", "posted for each valid message rejected",
           flag(m_config.bad_msg_flags), true)
      .add("aux_info", "node|node+app", "node",
           "source aux of the posts: the sending node, or node:app",
           [this](const std::string& v, std::string& why) {
             const std::string s = tolower(removeWhite(v));
             if (s != "node" && s != "node+app") return why = "expected node or node+app", false;
             m_config.aux_node_and_app = (s == "node+app");
             return true;
           });
  Interface()
      .subscribes("NODE_MESSAGE", "incoming node messages")
      .publishes("<var_name>", "the variable and value a message carries")
      .publishes("UMH_SUMMARY_MSGS", "total=N,valid=N,rejected=N")
      .publishes("<msg_flag / bad_msg_flag variables>", "the configured flags");
}

bool UFldMessageHandler::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_config.community = m_host_community.empty() ? GetCommunityName() : m_host_community;
  m_handler = std::make_unique<MessageHandler>(m_config);
  Register("NODE_MESSAGE", 0);
  return true;
}

bool UFldMessageHandler::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  Register("NODE_MESSAGE", 0);
  return true;
}

bool UFldMessageHandler::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail)
    if (msg.GetKey() == "NODE_MESSAGE")
      notifyPostings(*this, m_handler->handle(msg.GetString(), MOOSTime()));
  return true;
}

bool UFldMessageHandler::Iterate() {
  AppCastingMOOSApp::Iterate();
  notifyPostings(*this, m_handler->summary());
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldMessageHandler::buildReport() {
  const MessageHandler& h = *m_handler;
  const double now = MOOSTime();
  const std::string bar(54, '=');
  auto trunc = [this](const std::string& s) {
    return (m_appcast_trunc_msg > 0 && s.size() > static_cast<size_t>(m_appcast_trunc_msg))
               ? s.substr(0, m_appcast_trunc_msg)
               : s;
  };
  m_msgs << "Overall Totals Summary\n" << bar << "\n";
  m_msgs << "    Total Received Valid: " << h.valid() << "\n";
  m_msgs << "                 Invalid: " << h.invalid() << "\n";
  m_msgs << "                Rejected: " << h.rejected() << "\n";
  m_msgs << "     Time since last Msg: "
         << (h.lastMessageTime() < 0 ? std::string("n/a")
                                     : doubleToString(now - h.lastMessageTime(), 1))
         << "\n\n";
  m_msgs << "Per Source Node Summary\n" << bar << "\n";
  m_msgs << std::left << std::setw(10) << "Source" << std::setw(8) << "Total" << std::setw(10)
         << "Elapsed" << std::setw(18) << "Variable"
         << "Value\n";
  m_msgs << std::setw(10) << "------" << std::setw(8) << "-----" << std::setw(10) << "-------"
         << std::setw(18) << "--------"
         << "-----\n";
  for (const auto& [src, s] : h.sources())
    m_msgs << std::setw(10) << src << std::setw(8) << s.total << std::setw(10)
           << doubleToString(now - s.last_time, 1) << std::setw(18) << s.last_var
           << trunc(s.last_value) << "\n";
  m_msgs << "\nLast Few Messages: (oldest to newest)\n" << bar << "\n";
  auto list = [&](const char* title, const std::deque<std::string>& q) {
    m_msgs << title << "\n";
    if (q.empty()) m_msgs << "  NONE\n";
    for (const std::string& s : q) m_msgs << "  " << trunc(s) << "\n";
  };
  list("Valid Mgs:", h.recentValid());
  list("Invalid Mgs:", h.recentInvalid());
  list("Rejected Mgs:", h.recentRejected());
  return true;
}
