#include "RecordedMOOSDB.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "MOOSTime.h"
#include "WireCodec.h"

namespace moos::test {
namespace {

std::vector<CMOOSMsg> decodeOrThrow(const WireVectorChunk& c, const std::string& file) {
  std::vector<CMOOSMsg> msgs;
  std::string why;
  if (!wire::decodePacket(c.bytes, msgs, why))
    throw std::runtime_error(file + " chunk " + std::to_string(c.number) + ": " + why);
  return msgs;
}

bool all(const std::vector<CMOOSMsg>& msgs, const std::function<bool(const CMOOSMsg&)>& p) {
  for (const CMOOSMsg& m : msgs)
    if (!p(m)) return false;
  return !msgs.empty();
}

bool mentions(const CMOOSMsg& m, const std::string& name) {
  for (const std::string* s :
       {&m.m_sSrc, &m.m_sSrcAux, &m.m_sOriginatingCommunity, &m.m_sKey, &m.m_sVal})
    if (s->find(name) != std::string::npos) return true;
  return false;
}

std::chrono::steady_clock::time_point deadlineAfter(double s) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(s));
}

}  // namespace

std::string wireVectorPath(const std::string& file) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  return (std::filesystem::path(shared ? shared : "../shared") / "spec" / "moos-wire-vectors" /
          file)
      .string();
}

std::vector<WireVectorChunk> loadWireVector(const std::string& file) {
  const std::string path = wireVectorPath(file);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<WireVectorChunk> chunks;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("@ ", 0) == 0) {
      WireVectorChunk c;
      c.from_client = line.find("C->S") != std::string::npos;
      c.number = std::atoi(line.c_str() + line.find("chunk=") + 6);
      c.banner = line.find("kind=banner") != std::string::npos;
      chunks.push_back(c);
    } else if (!line.empty() && line[0] != '#' && !chunks.empty()) {
      std::istringstream hex(line);
      std::string byte;
      while (hex >> byte) chunks.back().bytes += static_cast<char>(std::stoi(byte, nullptr, 16));
    }
  }
  return chunks;
}

RecordedMOOSDB::RecordedMOOSDB(const std::string& vector_file)
    : chunks_(loadWireVector(vector_file)) {
  // Sort the recording into what the DB sent for which reason.
  std::deque<std::string> asked;  // requests of the recorded client not yet answered
  bool have_reply = false;
  for (const WireVectorChunk& c : chunks_) {
    if (c.from_client && c.banner) {
      if (recorded_banner_.empty()) recorded_banner_ = c.bytes;
      continue;
    }
    const std::vector<CMOOSMsg> msgs = decodeOrThrow(c, vector_file);
    if (c.from_client) {
      for (const CMOOSMsg& m : msgs) {
        if (m.m_cMsgType == MOOS_DATA && recorded_name_.empty()) {
          recorded_name_ = m.m_sVal;
          if (m.m_sKey != "asynchronous")
            throw std::runtime_error(vector_file + ": only asynchronous clients can be served");
        }
        if (m.m_cMsgType == MOOS_SERVER_REQUEST) asked.push_back(m.m_sKey);
      }
      recorded_client_msgs_.insert(recorded_client_msgs_.end(), msgs.begin(), msgs.end());
    } else if (!have_reply) {
      have_reply = true;
      handshake_reply_ = c.bytes;
      reply_is_poison_ = msgs.front().m_cMsgType == MOOS_POISON;
      if (!recorded_name_.empty() && mentions(msgs.front(), recorded_name_))
        throw std::runtime_error(vector_file + ": the recorded handshake reply names the client");
    } else if (all(msgs, [](const CMOOSMsg& m) { return m.m_cMsgType == MOOS_TIMING; })) {
      if (!echo_template_) echo_template_ = msgs.front();
    } else if (all(msgs, [](const CMOOSMsg& m) { return m.m_nID == MOOS_ID_SERVER_REQUEST; })) {
      if (asked.empty())
        throw std::runtime_error(vector_file + " chunk " + std::to_string(c.number) +
                                 ": a request answer without a request");
      answers_.emplace(asked.front(), c.bytes);  // the first answer to each request
      asked.pop_front();
    } else {
      pushes_.push_back(c.bytes);
    }
  }
  if (recorded_banner_.size() != wire::kBannerSize || recorded_name_.empty() || !have_reply)
    throw std::runtime_error(vector_file + ": no banner, handshake and reply recorded");
  if (!echo_template_) {  // the spec's echo (§3.6) when the recording shows none
    echo_template_ = CMOOSMsg(MOOS_TIMING, "_async_timing", 0.0, 0.0);
    echo_template_->m_dfVal2 = 0;
  }

  if (::pipe2(wake_, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;  // the kernel picks a free port
  socklen_t len = sizeof(addr);
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(listen_fd_, 1) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const std::string why = strerror(errno);
    for (int fd : {listen_fd_, wake_[0], wake_[1]})
      if (fd >= 0) ::close(fd);
    throw std::runtime_error("RecordedMOOSDB: cannot listen: " + why);
  }
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { serve(); });
}

RecordedMOOSDB::~RecordedMOOSDB() {
  const char stop = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_[1], &stop, 1);
  if (thread_.joinable()) thread_.join();
  for (int fd : {listen_fd_, client_fd_, wake_[0], wake_[1]})
    if (fd >= 0) ::close(fd);
}

void RecordedMOOSDB::serve() {
  pollfd p[2] = {{listen_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
  while (true) {
    if (::poll(p, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (p[1].revents) return;
    if (p[0].revents) break;
  }
  client_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (client_fd_ < 0) return problem("accept failed: " + std::string(strerror(errno)));
  int one = 1;
  setsockopt(client_fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  while (readSome() && handleInput()) {
  }
  ::shutdown(client_fd_, SHUT_RDWR);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  cv_.notify_all();
}

bool RecordedMOOSDB::readSome() {
  pollfd p[2] = {{client_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
  while (::poll(p, 2, -1) < 0)
    if (errno != EINTR) return false;
  if (p[1].revents) return false;
  char buf[1 << 16];
  ssize_t n;
  do n = ::recv(client_fd_, buf, sizeof(buf), 0);
  while (n < 0 && errno == EINTR);
  if (n <= 0) return false;
  in_.append(buf, static_cast<size_t>(n));
  return true;
}

bool RecordedMOOSDB::handleInput() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (banner_.size() < wire::kBannerSize) {
      const size_t take = std::min(wire::kBannerSize - banner_.size(), in_.size());
      banner_ += in_.substr(0, take);
      in_.erase(0, take);
      if (banner_.size() < wire::kBannerSize) return true;
      banner_matched_ = banner_ == recorded_banner_;
    }
  }
  cv_.notify_all();
  if (!bannerMatched()) {
    problem("the banner is not the recorded one");
    return false;
  }
  while (true) {
    uint32_t total = 0;
    std::string why;
    const auto status = wire::framePacket(in_, wire::kDefaultMaxPacket, total, why);
    if (status == wire::FrameStatus::NeedMore) return true;
    std::vector<CMOOSMsg> msgs;
    if (status == wire::FrameStatus::Bad ||
        !wire::decodePacket(std::string_view(in_).substr(0, total), msgs, why)) {
      problem("bad packet from the client: " + why);
      return false;
    }
    in_.erase(0, total);
    if (!handlePacket(msgs)) return false;
  }
}

bool RecordedMOOSDB::handlePacket(const std::vector<CMOOSMsg>& msgs) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    packets_.push_back(msgs);
  }
  cv_.notify_all();
  if (!handshaken_) {
    handshaken_ = true;
    if (msgs.size() != 1 || msgs.front().m_cMsgType != MOOS_DATA) {
      problem("the first packet is not a handshake");
      return false;
    }
    sendBytes(handshake_reply_);
    return !reply_is_poison_;  // the original closes after a POISON
  }
  bool push_due = false;
  for (const CMOOSMsg& m : msgs) {
    if (m.m_cMsgType == MOOS_TIMING) {
      CMOOSMsg echo = *echo_template_;
      echo.m_dfTime = m.m_dfTime;
      echo.m_dfVal = MOOSLocalTime();
      sendBytes(wire::encodePacket(std::vector<CMOOSMsg>{echo}));
      std::lock_guard<std::mutex> lock(mutex_);
      ++echoes_;
    } else if (m.m_cMsgType == MOOS_REGISTER || m.m_cMsgType == MOOS_WILDCARD_REGISTER) {
      push_due = !pushesSent();
    } else if (m.m_cMsgType == MOOS_SERVER_REQUEST) {
      if (push_due) sendPushes();  // registrations before the request, as the DB orders them
      push_due = false;
      if (auto a = answers_.find(m.m_sKey); a != answers_.end()) sendBytes(a->second);
    }
  }
  if (push_due) sendPushes();
  return true;
}

void RecordedMOOSDB::sendPushes() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pushes_sent_) return;
    pushes_sent_ = true;
  }
  for (const std::string& p : pushes_) sendBytes(p);
  cv_.notify_all();
}

void RecordedMOOSDB::sendBytes(const std::string& bytes) {
  std::string_view rest(bytes);
  while (!rest.empty()) {
    const ssize_t n = ::send(client_fd_, rest.data(), rest.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the client went away; the read side notices
    rest.remove_prefix(static_cast<size_t>(n));
  }
}

void RecordedMOOSDB::problem(const std::string& what) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    problems_.push_back(what);
  }
  cv_.notify_all();
}

std::string RecordedMOOSDB::receivedBanner() const { return locked(banner_); }

bool RecordedMOOSDB::bannerMatched() const { return locked(banner_matched_); }

std::vector<std::vector<CMOOSMsg>> RecordedMOOSDB::packets() const { return locked(packets_); }

std::vector<CMOOSMsg> RecordedMOOSDB::flattened() const {
  std::vector<CMOOSMsg> out;
  for (const auto& p : packets_) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<CMOOSMsg> RecordedMOOSDB::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return flattened();
}

std::vector<std::string> RecordedMOOSDB::problems() const { return locked(problems_); }

bool RecordedMOOSDB::pushesSent() const { return locked(pushes_sent_); }

int RecordedMOOSDB::timingEchoes() const { return locked(echoes_); }

bool RecordedMOOSDB::waitFor(const std::function<bool(const std::vector<CMOOSMsg>&)>& done,
                             double timeout_s) {
  const auto until = deadlineAfter(timeout_s);
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_until(lock, until, [&] { return done(flattened()); });
}

std::optional<CMOOSMsg> RecordedMOOSDB::waitForMessage(
    const std::function<bool(const CMOOSMsg&)>& match, double timeout_s) {
  std::optional<CMOOSMsg> found;
  waitFor(
      [&](const std::vector<CMOOSMsg>& msgs) {
        for (const CMOOSMsg& m : msgs)
          if (match(m)) {
            found = m;
            return true;
          }
        return false;
      },
      timeout_s);
  return found;
}

bool RecordedMOOSDB::waitClosed(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_until(lock, deadlineAfter(timeout_s), [this] { return closed_; });
}

}  // namespace moos::test
