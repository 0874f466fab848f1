// A stand-in for pShare in the uField integration tests: one client per MOOSDB that obeys
// the brokers' run-time share requests (PSHARE_CMD "cmd=output,src_name=..,dest_name=..,
// route=..") by forwarding each new value of src_name to the DB the route names, under
// dest_name, and that posts PSHARE_INPUT_SUMMARY as pShare does, so pHostInfo learns the
// community's input route. Routes are labels ("localhost:60001") mapped to DB ports here;
// no UDP socket is opened.
#pragma once

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "MOOSAsyncCommClient.h"

class ShareRelay {
 public:
  // route label -> MOOSDB port of the community listening on it.
  explicit ShareRelay(const std::map<std::string, int>& routes);
  ~ShareRelay();
  ShareRelay(const ShareRelay&) = delete;
  ShareRelay& operator=(const ShareRelay&) = delete;

  // Waits until a share of `src` toward `route` has been requested and set up.
  bool waitForShare(const std::string& src, const std::string& route, double timeout_s);
  // Every share set up so far, as "src->dest:route".
  std::set<std::string> shares() const;

 private:
  struct Community {
    std::string route;
    std::unique_ptr<MOOSAsyncCommClient> client;
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> out;  // src ->
  };
  void loop();
  void handle(Community& from, const CMOOSMsg& msg);

  std::vector<Community> communities_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool mail_ = false;
  std::set<std::string> shares_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};
