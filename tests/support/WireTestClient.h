// A blocking, wire-level MOOS client for tests: it speaks the protocol byte by byte with the
// codec, so a test can do what a real client does or exactly what a bad peer does.
//
//   moos::test::WireTestClient c(db.port());        // TCP connect to 127.0.0.1
//   CMOOSMsg w = c.handshake("sub");                // banner + handshake; WELCOME or POISON
//   c.registerVar("X");
//   c.notify("X", 3.5);                             // one packet per call
//   auto mail = c.collect([](auto& m){ return m.GetKey() == "X"; }, 5.0);
//
// Every receive has a time-out in seconds; receivePacket() returns nothing on time-out, on
// EOF or on a packet the codec rejects (closed() then tells the two apart). Errors on
// connect throw std::runtime_error. Messages are stamped with MOOSTime() and numbered like a
// real client (ids from 0; server requests -2).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "MOOSMsg.h"

namespace moos::test {

class WireTestClient {
 public:
  explicit WireTestClient(int port, const std::string& host = "127.0.0.1");
  ~WireTestClient();
  WireTestClient(const WireTestClient&) = delete;
  WireTestClient& operator=(const WireTestClient&) = delete;

  // Sends the banner and the handshake packet in one write (key "asynchronous" unless
  // `async` is false) and returns the first message of the reply (type 'W' or 'K'); a
  // message of type MOOS_NOT_SET if the DB closed or did not answer within `timeout_s`.
  CMOOSMsg handshake(const std::string& name, bool async = true, double timeout_s = 5.0);
  const std::string& name() const { return name_; }

  void sendRaw(std::string_view bytes);              // anything, e.g. a bad banner
  void send(const std::vector<CMOOSMsg>& messages);  // one packet
  // Convenience posts, each one packet: NOTIFY double / string / binary, REGISTER,
  // UNREGISTER, wildcard (un)register, SERVER_REQUEST, TIMING.
  void notify(const std::string& key, double value);
  void notify(const std::string& key, const std::string& value);
  void notifyBinary(const std::string& key, const std::string& bytes);
  void registerVar(const std::string& key, double interval = 0);
  void unregisterVar(const std::string& key);
  void wildcardRegister(const std::string& var_pattern, const std::string& app_pattern,
                        double interval = 0);
  void wildcardUnregister(const std::string& var_pattern, const std::string& app_pattern);
  void serverRequest(const std::string& what);
  void timing();
  // Message builders with this client's name, ids and clock, for send().
  CMOOSMsg makeNotify(const std::string& key, double value);
  CMOOSMsg makeNotify(const std::string& key, const std::string& value, char data_type = 'S');
  CMOOSMsg makeTiming() const;

  // One packet's messages; nothing on time-out, EOF or a bad packet.
  std::optional<std::vector<CMOOSMsg>> receivePacket(double timeout_s);
  // Reads packets until `done` is true for a message or `timeout_s` passes, and returns
  // every message read except TIMING echoes (the one that satisfied `done` included).
  std::vector<CMOOSMsg> collect(const std::function<bool(const CMOOSMsg&)>& done, double timeout_s);
  // Waits up to `timeout_s` for the server to close the connection, discarding any data.
  bool waitClosed(double timeout_s);
  bool closed() const { return closed_; }

  // Shrinks the kernel receive buffer (before handshake) so a stalled reader backs up soon.
  void setReceiveBuffer(int bytes);
  int fd() const { return fd_; }

 private:
  bool fill(size_t need, double deadline);
  int fd_ = -1;
  std::string name_;
  std::string in_;
  int32_t next_id_ = 0;
  bool closed_ = false;
};

}  // namespace moos::test
