#include "ShareRelay.h"

#include <chrono>

#include "MBUtils.h"

ShareRelay::ShareRelay(const std::map<std::string, int>& routes) {
  for (const auto& [route, port] : routes) {
    Community c;
    c.route = route;
    c.client = std::make_unique<MOOSAsyncCommClient>();
    c.client->SetOnMailCallBack([this] {
      std::lock_guard<std::mutex> lock(mutex_);
      mail_ = true;
      cv_.notify_all();
    });
    MOOSClientOptions o;
    o.host = "127.0.0.1";
    o.port = port;
    o.name = "pShare";
    o.quiet = true;
    c.client->Run(o);
    c.client->Register("PSHARE_CMD", 0);
    c.client->WaitUntilConnected(5);
    c.client->Notify("PSHARE_INPUT_SUMMARY", route);
    communities_.push_back(std::move(c));
  }
  thread_ = std::thread([this] { loop(); });
}

ShareRelay::~ShareRelay() {
  stop_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cv_.notify_all();
  }
  thread_.join();
  for (Community& c : communities_) c.client->Close();
}

void ShareRelay::loop() {
  while (!stop_) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // The callback wakes us; the bound only covers mail queued before it was set.
      cv_.wait_for(lock, std::chrono::milliseconds(100), [this] { return mail_ || stop_; });
      mail_ = false;
    }
    for (Community& c : communities_) {
      MOOSMSG_LIST mail;
      c.client->Fetch(mail);
      for (const CMOOSMsg& m : mail) handle(c, m);
    }
  }
}

void ShareRelay::handle(Community& from, const CMOOSMsg& msg) {
  if (msg.GetKey() == "PSHARE_CMD") {
    const std::string cmd = msg.GetString();
    const std::string src = tokStringParse(cmd, "src_name", ',', '=');
    const std::string dest = tokStringParse(cmd, "dest_name", ',', '=');
    const std::string route = tokStringParse(cmd, "route", ',', '=');
    if (tokStringParse(cmd, "cmd", ',', '=') != "output" || src.empty() || route.empty()) return;
    auto& targets = from.out[src];
    const std::pair<std::string, std::string> target{dest.empty() ? src : dest, route};
    for (const auto& t : targets)
      if (t == target) return;
    targets.push_back(target);
    from.client->Register(src, 0);
    std::lock_guard<std::mutex> lock(mutex_);
    shares_.insert(src + "->" + target.first + ":" + route);
    cv_.notify_all();
    return;
  }
  auto it = from.out.find(msg.GetKey());
  if (it == from.out.end()) return;
  for (const auto& [dest, route] : it->second) {
    for (Community& to : communities_) {
      if (to.route != route) continue;
      if (msg.IsDouble())
        to.client->Notify(dest, msg.GetDouble());
      else
        to.client->Notify(dest, msg.GetString());
    }
  }
}

bool ShareRelay::waitForShare(const std::string& src, const std::string& route, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    for (const std::string& s : shares_)
      if (strBegins(s, src + "->") && strEnds(s, ":" + route)) return true;
    return false;
  });
}

std::set<std::string> ShareRelay::shares() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shares_;
}
