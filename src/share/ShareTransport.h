// The part that carries pShare's frames between communities, behind one interface: LCM
// (udpm or tcpq, LcmTransport) in the program, an in-process bus in unit tests. Endpoints
// come from ShareChannel (an LCM URL and a channel or channel regex).
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "ShareChannel.h"

class ShareTransport {
 public:
  // Runs on the transport's own thread for each frame that arrives on a subscription.
  using Receiver = std::function<void(const std::string& channel, std::string_view bytes)>;

  virtual ~ShareTransport() = default;

  // Set once, before the first subscribe().
  void setReceiver(Receiver receiver) { receiver_ = std::move(receiver); }

  // Thread-safe. False (with `error`) if the endpoint cannot be opened or the send fails.
  virtual bool publish(const LcmEndpoint& to, std::string_view bytes, std::string& error) = 0;
  // Frames published to channels that fully match `what.channel` on `what.url` are passed
  // to the receiver from now on.
  virtual bool subscribe(const LcmEndpoint& what, std::string& error) = 0;

 protected:
  void deliver(const std::string& channel, std::string_view bytes) const {
    if (receiver_) receiver_(channel, bytes);
  }

 private:
  Receiver receiver_;
};
