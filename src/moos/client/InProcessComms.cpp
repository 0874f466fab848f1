#include "InProcessComms.h"

#include "MOOSTime.h"

InProcessComms::InProcessComms(std::string name, std::string community)
    : name_(std::move(name)), community_(std::move(community)) {}

void InProcessComms::Connect() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connected_ = true;
  }
  FireConnect();
}

void InProcessComms::Disconnect() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connected_ = false;
  }
  FireDisconnect();
}

void InProcessComms::Deliver(CMOOSMsg msg) {
  msg.m_cMsgType = MOOS_NOTIFY;
  if (msg.m_sOriginatingCommunity.empty()) msg.m_sOriginatingCommunity = community_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    inbox_.push_back(std::move(msg));
  }
  FireMail();
}

void InProcessComms::Deliver(const std::string& var, double value, const std::string& source,
                             double time) {
  CMOOSMsg msg(MOOS_NOTIFY, var, value, time);
  msg.SetSource(source);
  Deliver(std::move(msg));
}

void InProcessComms::Deliver(const std::string& var, const std::string& value,
                             const std::string& source, double time) {
  CMOOSMsg msg(MOOS_NOTIFY, var, value, time);
  msg.SetSource(source);
  Deliver(std::move(msg));
}

std::vector<CMOOSMsg> InProcessComms::Posted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return posted_;
}

std::vector<CMOOSMsg> InProcessComms::PostedTo(const std::string& var) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<CMOOSMsg> out;
  for (const CMOOSMsg& m : posted_)
    if (m.GetKey() == var) out.push_back(m);
  return out;
}

void InProcessComms::ClearPosted() {
  std::lock_guard<std::mutex> lock(mutex_);
  posted_.clear();
}

bool InProcessComms::Post(CMOOSMsg& msg) {
  msg.SetSource(name_);
  return PostKeepingSource(msg);
}

bool InProcessComms::PostKeepingSource(CMOOSMsg& msg) {
  if (msg.GetKey().empty()) return false;
  if (msg.GetTime() < 0) msg.SetTime(MOOSTime());
  bool echo = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg.m_nID = next_id_++;
    posted_.push_back(msg);
    echo = echo_ && subs_.covers(msg.GetKey(), name_);
  }
  if (echo) Deliver(msg);
  return true;
}

bool InProcessComms::Register(const std::string& var, double interval) {
  std::lock_guard<std::mutex> lock(mutex_);
  return subs_.add(var, interval);
}

bool InProcessComms::Register(const std::string& var_pattern, const std::string& app_pattern,
                              double interval) {
  std::lock_guard<std::mutex> lock(mutex_);
  return subs_.add(var_pattern, app_pattern, interval);
}

bool InProcessComms::UnRegister(const std::string& var) {
  std::lock_guard<std::mutex> lock(mutex_);
  return subs_.remove(var);
}

bool InProcessComms::UnRegister(const std::string& var_pattern, const std::string& app_pattern) {
  std::lock_guard<std::mutex> lock(mutex_);
  return subs_.remove(var_pattern, app_pattern);
}

bool InProcessComms::Fetch(MOOSMSG_LIST& mail) {
  std::lock_guard<std::mutex> lock(mutex_);
  bool any = !inbox_.empty();
  mail.splice(mail.end(), inbox_);
  return any;
}

bool InProcessComms::HasMail() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !inbox_.empty();
}

bool InProcessComms::ServerRequest(const std::string& /*what*/, MOOSMSG_LIST& /*answers*/,
                                   double /*timeout_s*/) {
  return false;  // there is no DB to answer
}

bool InProcessComms::IsConnected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return connected_;
}
