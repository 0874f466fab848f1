// A transport without sockets for unit tests: every InProcessTransport on one
// InProcessBus hears what any of them publishes (itself included, as udpm loops back),
// when it subscribed to that URL (options such as ttl aside) and a matching channel. Delivery is
// synchronous, on the publisher's thread.
#pragma once

#include <memory>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

#include "ShareTransport.h"

class InProcessBus {
 public:
  struct Member;
  std::shared_ptr<Member> join();
  void publish(const LcmEndpoint& to, std::string_view bytes);
  size_t published() const;  // frames put on the bus so far

 private:
  friend class InProcessTransport;
  mutable std::mutex mutex_;
  std::vector<std::weak_ptr<Member>> members_;
  size_t published_ = 0;
};

class InProcessTransport : public ShareTransport {
 public:
  explicit InProcessTransport(InProcessBus& bus);

  bool publish(const LcmEndpoint& to, std::string_view bytes, std::string& error) override;
  bool subscribe(const LcmEndpoint& what, std::string& error) override;

 private:
  InProcessBus& bus_;
  std::shared_ptr<InProcessBus::Member> member_;
};

struct InProcessBus::Member {
  struct Sub {
    std::string url;
    std::regex channel;
  };
  std::mutex mutex;
  std::vector<Sub> subs;
  std::function<void(const std::string&, std::string_view)> deliver;
};
