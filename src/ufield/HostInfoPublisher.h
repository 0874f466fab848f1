// What pHostInfo posts and when (users guide ch. 55), free of MOOS: the five PHI_HOST_*
// variables on the first iteration, again on HOST_INFO_REQUEST or when pShare's input routes
// change, and every 10 s otherwise (the original re-posts at that rate, so brokers that start
// later still hear it). PHI_HOST_INFO waits up to 5 s for PSHARE_INPUT_SUMMARY, since without
// pShare's routes the brokers count it as incomplete.
#pragma once

#include <string>
#include <vector>

#include "HostIPDetector.h"
#include "HostRecord.h"
#include "Posting.h"

struct HostInfoSettings {
  HostIPOptions ip;
  std::string community;
  std::string port_db;
  std::string timewarp;
};

class HostInfoPublisher {
 public:
  static constexpr double kRepostInterval = 10;  // s
  static constexpr double kRoutesWait = 5;       // s

  explicit HostInfoPublisher(HostInfoSettings settings) : settings_(std::move(settings)) {}

  void requestRepost() { requested_ = true; }
  void onInputSummary(const std::string& summary);

  // `interfaces` is the machine's current list (systemInterfaces() in the app).
  Postings iterate(double now, const std::vector<NetInterface>& interfaces);

  const HostIPResult& lastResult() const { return result_; }
  const HostRecord& lastRecord() const { return record_; }
  const std::string& iroutes() const { return iroutes_; }
  const HostInfoSettings& settings() const { return settings_; }

 private:
  HostInfoSettings settings_;
  HostIPResult result_;
  HostRecord record_;
  std::string iroutes_;
  bool requested_ = true;  // the first iteration posts
  bool info_posted_ = false;
  double start_ = -1;
  double last_post_ = 0;
};
