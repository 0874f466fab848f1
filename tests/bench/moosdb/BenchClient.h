// A lean wire-level client for the benchmark: blocking TCP, packets pre-encoded by the
// caller, and a receive loop that scans messages in place (no per-message allocation), so
// the client costs far less than the DB it measures. Speaks the protocol like a real
// asynchronous client, heartbeat included, so it runs against any MOOSDB.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

struct MsgView {
  char msg_type;
  char data_type;
  std::string_view source;
  std::string_view key;
  double time;
  double dval;
  std::string_view sval;
};

class BenchClient {
 public:
  BenchClient(const std::string& host, int port);
  ~BenchClient();
  BenchClient(const BenchClient&) = delete;
  BenchClient& operator=(const BenchClient&) = delete;

  // Sends banner + handshake; false unless a WELCOME comes back within 5 s.
  bool handshake(const std::string& name);
  // Handshake split in two so many clients can connect at once: send, then await.
  void sendHandshake(const std::string& name);
  bool awaitWelcome(double timeout_s);

  const std::string& name() const { return name_; }
  // The name put in the source field of what it sends, for a link without a handshake (the
  // byte relay); handshake() sets it too.
  void setName(const std::string& name) { name_ = name; }
  void sendAll(std::string_view bytes);
  void registerVar(const std::string& key);
  void timing();

  // Calls `on` for every message received until it returns false or `timeout_s` passes
  // without data; TIMING echoes are skipped. Sends a TIMING heartbeat every second while
  // waiting, as a real client does. Returns false on time-out or a closed connection.
  bool receive(const std::function<bool(const MsgView&)>& on, double timeout_s);
  // Discards input until none arrives for `quiet_s` seconds.
  void drain(double quiet_s);
  // Shrinks the kernel receive buffer so a client that stops reading backs up quickly.
  void setReceiveBuffer(int bytes);

 private:
  int fd_ = -1;
  std::string name_;
  std::vector<char> buf_;
  size_t head_ = 0, tail_ = 0;
  double last_timing_ = 0;
};

// Appends a one-message packet (NOTIFY) to `out`; for building send buffers up front.
void appendNotifyPacket(std::string& out, const std::string& source, const std::string& key,
                        double value, const std::string& payload, char data_type);
double monotonicSeconds();
