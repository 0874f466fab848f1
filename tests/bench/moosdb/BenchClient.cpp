#include "BenchClient.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "MOOSTime.h"
#include "WireCodec.h"

namespace {

int32_t readInt(const char* p) {
  int32_t v;
  std::memcpy(&v, p, 4);
  return v;  // the benchmark runs on little-endian hosts only (checked in main)
}

// A blocking receive returns after this long without data, so receive() can send its
// heartbeat and check its deadline.
constexpr double kReceiveSlice = 0.1;

double readDouble(const char* p) {
  double v;
  std::memcpy(&v, p, 8);
  return v;
}

// Scans one message at p (its length already checked against the packet); false if the
// fields do not fit.
bool scan(const char* p, const char* end, MsgView& m) {
  const char* q = p + 8;
  m.msg_type = *q++;
  m.data_type = *q++;
  std::string_view strings[4];
  for (auto& s : strings) {
    if (end - q < 4) return false;
    const int32_t n = readInt(q);
    q += 4;
    if (n < 0 || end - q < n) return false;
    s = std::string_view(q, static_cast<size_t>(n));
    q += n;
  }
  if (end - q < 28) return false;
  m.source = strings[0];
  m.key = strings[3];
  m.time = readDouble(q);
  m.dval = readDouble(q + 8);
  const int32_t n = readInt(q + 24);
  q += 28;
  if (n < 0 || end - q < n) return false;
  m.sval = std::string_view(q, static_cast<size_t>(n));
  return true;
}

}  // namespace

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

BenchClient::BenchClient(const std::string& host, int port) : buf_(256u << 10) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (fd_ < 0 || inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1 ||
      ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0)
    throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port));
  int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  const timeval slice{0, static_cast<suseconds_t>(kReceiveSlice * 1e6)};
  setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &slice, sizeof(slice));
}

BenchClient::~BenchClient() {
  if (fd_ >= 0) ::close(fd_);
}

void BenchClient::setReceiveBuffer(int bytes) {
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof(bytes));
}

void BenchClient::sendAll(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("send failed for " + name_);
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void BenchClient::sendHandshake(const std::string& name) {
  name_ = name;
  CMOOSMsg hello(MOOS_DATA, "asynchronous", name, MOOSTime());
  sendAll(moos::wire::banner() + moos::wire::encodePacket(std::vector<CMOOSMsg>{hello}));
  last_timing_ = monotonicSeconds();
}

bool BenchClient::awaitWelcome(double timeout_s) {
  bool welcomed = false;
  receive(
      [&](const MsgView& m) {
        welcomed = m.msg_type == MOOS_WELCOME;
        return false;
      },
      timeout_s);
  return welcomed;
}

bool BenchClient::handshake(const std::string& name) {
  sendHandshake(name);
  return awaitWelcome(5);
}

void BenchClient::registerVar(const std::string& key) {
  CMOOSMsg m(MOOS_REGISTER, key, 0.0, MOOSTime());
  m.m_sSrc = name_;
  sendAll(moos::wire::encodePacket(std::vector<CMOOSMsg>{m}));
}

void BenchClient::timing() {
  CMOOSMsg t(MOOS_TIMING, "_async_timing", 0.0, MOOSLocalTime());
  sendAll(moos::wire::encodePacket(std::vector<CMOOSMsg>{t}));
  last_timing_ = monotonicSeconds();
}

bool BenchClient::receive(const std::function<bool(const MsgView&)>& on, double timeout_s) {
  double deadline = monotonicSeconds() + timeout_s;
  for (;;) {
    // Whole packets first.
    bool partial_fits = false;  // an incomplete packet that fits from head_: no move needed
    while (tail_ - head_ >= 4) {
      const int32_t total = readInt(buf_.data() + head_);
      if (total < 9) return false;
      if (tail_ - head_ < static_cast<size_t>(total)) {
        if (static_cast<size_t>(total) > buf_.size() - head_) {
          std::memmove(buf_.data(), buf_.data() + head_, tail_ - head_);
          tail_ -= head_;
          head_ = 0;
          if (static_cast<size_t>(total) > buf_.size()) buf_.resize(total);
        }
        partial_fits = true;
        break;
      }
      const char* p = buf_.data() + head_ + 9;
      const char* end = buf_.data() + head_ + total;
      const int32_t count = readInt(buf_.data() + head_ + 4);
      head_ += total;
      bool go_on = true;
      for (int32_t i = 0; i < count && go_on; ++i) {
        if (end - p < 4) return false;
        const int32_t len = readInt(p);
        if (len < 54 || end - p < len) return false;
        MsgView m;
        if (!scan(p, p + len, m)) return false;
        p += len;
        if (m.msg_type == MOOS_TIMING) continue;
        go_on = on(m);
      }
      if (!go_on) return true;
    }
    if (head_ == tail_) head_ = tail_ = 0;
    if (!partial_fits && buf_.size() - tail_ < (64u << 10)) {
      std::memmove(buf_.data(), buf_.data() + head_, tail_ - head_);
      tail_ -= head_;
      head_ = 0;
      if (buf_.size() - tail_ < (64u << 10)) buf_.resize(buf_.size() * 2);
    }
    const double now = monotonicSeconds();
    if (now - last_timing_ > 1.0) timing();
    if (now > deadline) return false;
    // A plain blocking receive while the wait may be long: one system call per arrival,
    // which is a visible share of a round trip. Near the deadline, poll for the rest.
    const double left = deadline - now;
    if (left < kReceiveSlice) {
      pollfd pfd{fd_, POLLIN, 0};
      const int r = ::poll(&pfd, 1, static_cast<int>(left * 1000) + 1);
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) continue;
    }
    const ssize_t n = ::recv(fd_, buf_.data() + tail_, buf_.size() - tail_, 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n <= 0) return false;
    tail_ += static_cast<size_t>(n);
    deadline = monotonicSeconds() + timeout_s;  // the time-out is for silence, not in total
  }
}

void BenchClient::drain(double quiet_s) {
  receive([](const MsgView&) { return true; }, quiet_s);
}

void appendNotifyPacket(std::string& out, const std::string& source, const std::string& key,
                        double value, const std::string& payload, char data_type) {
  CMOOSMsg m(MOOS_NOTIFY, key, payload, 0.0);
  m.m_cDataType = data_type;
  m.m_sSrc = source;
  m.m_dfVal = value;
  moos::wire::PacketWriter w(out);
  w.add(m);
  w.finish();
}
