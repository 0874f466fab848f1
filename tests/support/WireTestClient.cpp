#include "WireTestClient.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "MOOSTime.h"
#include "WireCodec.h"

namespace moos::test {
namespace {

double monotonic() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string formatInterval(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

WireTestClient::WireTestClient(int port, const std::string& host) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("socket failed: " + std::string(strerror(errno)));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1)
    throw std::runtime_error("bad IPv4 address " + host);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    const std::string why = strerror(errno);
    ::close(fd_);
    throw std::runtime_error("connect to " + host + ":" + std::to_string(port) + ": " + why);
  }
  int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

WireTestClient::~WireTestClient() {
  if (fd_ >= 0) ::close(fd_);
}

void WireTestClient::setReceiveBuffer(int bytes) {
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof(bytes));
}

void WireTestClient::sendRaw(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      closed_ = true;
      return;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void WireTestClient::send(const std::vector<CMOOSMsg>& messages) {
  sendRaw(wire::encodePacket(messages));
}

CMOOSMsg WireTestClient::handshake(const std::string& name, bool async, double timeout_s) {
  name_ = name;
  CMOOSMsg hello(MOOS_DATA, async ? "asynchronous" : "", name, MOOSTime());
  std::string bytes = wire::banner();
  bytes += wire::encodePacket(std::vector<CMOOSMsg>{hello});
  sendRaw(bytes);
  auto reply = receivePacket(timeout_s);
  if (!reply || reply->empty()) return CMOOSMsg();
  return reply->front();
}

CMOOSMsg WireTestClient::makeNotify(const std::string& key, double value) {
  CMOOSMsg m(MOOS_NOTIFY, key, value, MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  return m;
}

CMOOSMsg WireTestClient::makeNotify(const std::string& key, const std::string& value,
                                    char data_type) {
  CMOOSMsg m(MOOS_NOTIFY, key, value, MOOSTime());
  m.m_cDataType = data_type;
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  return m;
}

CMOOSMsg WireTestClient::makeTiming() const {
  CMOOSMsg m(MOOS_TIMING, "_async_timing", 0.0, MOOSLocalTime());
  return m;
}

void WireTestClient::notify(const std::string& key, double value) {
  send({makeNotify(key, value)});
}
void WireTestClient::notify(const std::string& key, const std::string& value) {
  send({makeNotify(key, value)});
}
void WireTestClient::notifyBinary(const std::string& key, const std::string& bytes) {
  send({makeNotify(key, bytes, MOOS_BINARY_STRING)});
}

void WireTestClient::registerVar(const std::string& key, double interval) {
  CMOOSMsg m(MOOS_REGISTER, key, interval, MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  send({m});
}

void WireTestClient::unregisterVar(const std::string& key) {
  CMOOSMsg m(MOOS_UNREGISTER, key, 0.0, MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  send({m});
}

void WireTestClient::wildcardRegister(const std::string& var_pattern,
                                      const std::string& app_pattern, double interval) {
  CMOOSMsg m(MOOS_WILDCARD_REGISTER, name_,
             "AppPattern=" + app_pattern + ",VarPattern=" + var_pattern +
                 ",Interval=" + formatInterval(interval),
             MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  send({m});
}

void WireTestClient::wildcardUnregister(const std::string& var_pattern,
                                        const std::string& app_pattern) {
  CMOOSMsg m(MOOS_WILDCARD_UNREGISTER, name_,
             "AppPattern=" + app_pattern + ",VarPattern=" + var_pattern + ",Interval=0",
             MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = next_id_++;
  send({m});
}

void WireTestClient::serverRequest(const std::string& what) {
  CMOOSMsg m(MOOS_SERVER_REQUEST, what, std::string(), MOOSTime());
  m.m_sSrc = name_;
  m.m_nID = MOOS_ID_SERVER_REQUEST;
  send({m});
}

void WireTestClient::timing() { send({makeTiming()}); }

bool WireTestClient::fill(size_t need, double deadline) {
  char buf[1 << 16];
  while (in_.size() < need) {
    const double left = deadline - monotonic();
    if (left <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left * 1000) + 1);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closed_ = true;
      return false;
    }
    in_.append(buf, static_cast<size_t>(n));
  }
  return true;
}

std::optional<std::vector<CMOOSMsg>> WireTestClient::receivePacket(double timeout_s) {
  const double deadline = monotonic() + timeout_s;
  if (!fill(4, deadline)) return std::nullopt;
  uint32_t total = 0;
  std::string why;
  auto status = wire::framePacket(in_, 0x7fffffff, total, why);
  if (status == wire::FrameStatus::Bad) return std::nullopt;
  if (!fill(total, deadline)) return std::nullopt;
  std::vector<CMOOSMsg> out;
  const bool ok = wire::decodePacket(std::string_view(in_).substr(0, total), out, why);
  in_.erase(0, total);
  if (!ok) return std::nullopt;
  return out;
}

std::vector<CMOOSMsg> WireTestClient::collect(const std::function<bool(const CMOOSMsg&)>& done,
                                              double timeout_s) {
  std::vector<CMOOSMsg> got;
  const double deadline = monotonic() + timeout_s;
  for (;;) {
    const double left = deadline - monotonic();
    if (left <= 0) return got;
    auto packet = receivePacket(left);
    if (!packet) return got;
    bool finished = false;
    for (CMOOSMsg& m : *packet) {
      if (m.m_cMsgType == MOOS_TIMING) continue;
      finished = finished || done(m);
      got.push_back(std::move(m));
    }
    if (finished) return got;
  }
}

bool WireTestClient::waitClosed(double timeout_s) {
  const double deadline = monotonic() + timeout_s;
  char buf[1 << 16];
  while (!closed_) {
    const double left = deadline - monotonic();
    if (left <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left * 1000) + 1);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) closed_ = true;
  }
  in_.clear();
  return true;
}

}  // namespace moos::test
