// An in-process stand-in for a MOOSDB connection, for unit tests of app logic: it records
// what the app posts and subscribes, and lets the test hand it mail and connection events.
// With echo on, posts to a subscribed variable come back as mail, as the DB does.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "MOOSComms.h"
#include "SubscriptionSet.h"

class InProcessComms : public MOOSComms {
 public:
  explicit InProcessComms(std::string name, std::string community = "test");

  // Test side.
  void Connect();     // marks connected and runs the connect callback
  void Disconnect();  // marks disconnected and runs the disconnect callback
  // Queues mail as if the DB had pushed it (type forced to NOTIFY, community filled in).
  void Deliver(CMOOSMsg msg);
  void Deliver(const std::string& var, double value, const std::string& source = "test_src",
               double time = -1);
  void Deliver(const std::string& var, const std::string& value,
               const std::string& source = "test_src", double time = -1);
  void SetEcho(bool echo) { echo_ = echo; }

  // Everything posted so far (stamped as the real client would), and helpers over it.
  std::vector<CMOOSMsg> Posted() const;
  std::vector<CMOOSMsg> PostedTo(const std::string& var) const;
  void ClearPosted();
  const SubscriptionSet& Subscriptions() const { return subs_; }

  // MOOSComms
  bool Post(CMOOSMsg& msg) override;
  bool PostKeepingSource(CMOOSMsg& msg) override;
  bool Register(const std::string& var, double interval = 0) override;
  bool Register(const std::string& var_pattern, const std::string& app_pattern,
                double interval) override;
  bool UnRegister(const std::string& var) override;
  bool UnRegister(const std::string& var_pattern, const std::string& app_pattern) override;
  bool Fetch(MOOSMSG_LIST& mail) override;
  bool HasMail() const override;
  bool ServerRequest(const std::string& what, MOOSMSG_LIST& answers,
                     double timeout_s = 2.0) override;
  bool IsConnected() const override;
  std::string GetCommunityName() const override { return community_; }
  std::string GetMOOSName() const override { return name_; }

 private:
  std::string name_;
  std::string community_;
  bool echo_ = false;
  bool connected_ = false;
  int next_id_ = 0;
  mutable std::mutex mutex_;
  SubscriptionSet subs_;
  MOOSMSG_LIST inbox_;
  std::vector<CMOOSMsg> posted_;
};
