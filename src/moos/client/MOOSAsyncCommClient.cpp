#include "MOOSAsyncCommClient.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "LockStepProtocol.h"
#include "MBUtils.h"
#include "MOOSTime.h"
#include "SkewEstimator.h"
#include "SubscriptionSet.h"
#include "WireCodec.h"

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

constexpr double kHeartbeatPeriod = 1.0;  // real seconds between TIMING messages (§6.1)
constexpr auto kHeartbeatCheck = std::chrono::milliseconds(333);
constexpr size_t kReadChunk = 256 * 1024;
constexpr size_t kLockStepBatchBytes = 1u << 20;  // a tick's posts beyond this go out early

std::string localHostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return {};
  return buf;
}

bool isSubscriptionMessage(const CMOOSMsg& m) {
  return m.m_cMsgType == MOOS_REGISTER || m.m_cMsgType == MOOS_UNREGISTER ||
         m.m_cMsgType == MOOS_WILDCARD_REGISTER || m.m_cMsgType == MOOS_WILDCARD_UNREGISTER;
}

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s < 0 ? 0 : s));
}

}  // namespace

class MOOSAsyncCommClient::Impl {
 public:
  explicit Impl(MOOSAsyncCommClient& owner) : owner_(owner) {}

  bool start(const MOOSClientOptions& options);
  void close(bool flush);
  bool flush(double timeout_s);
  bool waitConnected(double timeout_s);

  bool post(CMOOSMsg& msg, bool keep_id = false, bool keep_source = false);
  bool subscribe(CMOOSMsg msg, bool recorded);  // caller holds mutex_
  bool fetch(MOOSMSG_LIST& mail);
  bool hasMail() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return !inbox_.empty();
  }
  bool serverRequest(const std::string& what, MOOSMSG_LIST& answers, double timeout_s);
  std::optional<size_t> readInline(double timeout_s);

  // Everything below the lock is shared between the caller threads and the comms thread.
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  SubscriptionSet subs_;
  bool connected_ = false;
  // Written with connected_ under the lock, read without it (the app loop asks every turn).
  std::atomic<LockStepLink> link_{LockStepLink::NotConnected};
  bool poisoned_ = false;
  bool running_ = false;
  bool stopping_ = false;
  std::string poison_reason_;
  std::string community_;
  std::string db_host_;
  size_t dropped_ = 0;
  MOOSClientOptions opt_;

 private:
  // Comms-thread side.
  void connect();
  void scheduleRetry();
  void onHandshakeSent(uint64_t gen);
  void readMore(uint64_t gen);
  void onRead(uint64_t gen, size_t n);
  bool handleWelcome(const std::vector<CMOOSMsg>& msgs);
  void handlePacket(std::vector<CMOOSMsg>& msgs);
  // Fills write_buf_ with the next packet and marks it in flight; false if there is nothing
  // to send or a write is already in flight. Caller holds mutex_.
  bool fillPacket(double now_real, bool honour_pacing);
  void kickWrite();
  void writeNow();  // caller holds mutex_
  void written(uint64_t gen, const boost::system::error_code& ec);
  // Ends inline reading before the socket closes (caller holds `lock` on mutex_).
  void stopInlineReads(std::unique_lock<std::mutex>& lock);
  // Frames and queues the packets in inline_buf_; false (with `why`) on a bad packet.
  bool takeInlinePackets(size_t& queued, std::string& why);
  void heartbeat(uint64_t gen);
  void fail(uint64_t gen, const std::string& why);
  void stamp(CMOOSMsg& m, bool keep_source = false);  // caller holds mutex_
  void requestKick();                                 // caller holds mutex_
  void say(const std::string& text) const {
    if (!opt_.quiet) std::fprintf(stderr, "%s\n", text.c_str());
  }

  MOOSAsyncCommClient& owner_;
  asio::io_context io_;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work_;
  tcp::resolver resolver_{io_};
  tcp::socket socket_{io_};
  asio::steady_timer retry_timer_{io_};
  asio::steady_timer heartbeat_timer_{io_};
  asio::steady_timer handshake_timer_{io_};
  asio::steady_timer pacing_timer_{io_};
  std::thread thread_;

  // Shared, under mutex_.
  std::deque<CMOOSMsg> outbox_;
  size_t outbox_bytes_ = 0;
  std::vector<CMOOSMsg> inflight_;  // being written; re-queued if the write fails
  bool writing_ = false;
  bool kick_pending_ = false;
  bool read_paused_ = false;
  uint64_t paused_gen_ = 0;     // the connection whose reading is paused
  uint64_t connected_gen_ = 0;  // gen_ of the connection connected_ is about
  double last_timing_real_ = 0;
  // Lock-step: once joined, the comms thread stops reading and the app thread reads while it
  // waits for a tick (readInline), so a tick wakes the thread that acts on it.
  bool inline_reads_ = false;
  bool reading_inline_ = false;  // a thread is in readInline's poll/recv
  std::string inline_buf_;       // bytes read, not yet a whole packet (the reader's)
  MOOSMSG_LIST inbox_;
  size_t inbox_bytes_ = 0;
  int32_t next_id_ = 0;

  // Comms thread only.
  uint64_t gen_ = 0;  // connection attempt number; stale handlers compare against it
  bool awaiting_welcome_ = false;
  std::string write_buf_;
  std::string read_buf_;
  std::vector<char> chunk_ = std::vector<char>(kReadChunk);
  double write_pacing_s_ = 0;
  double paced_until_real_ = 0;  // no packet before this (real time) unless a TIMING is due
  bool db_async_ = true;
  std::string last_failure_;  // the last connection failure reported
  double next_retry_s_ = -1;  // delay before the next connection attempt; < 0: the first
  SkewEstimator skew_;
};

bool MOOSAsyncCommClient::Impl::start(const MOOSClientOptions& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_ || options.name.empty() || options.port <= 0 || options.port > 65535) return false;
  opt_ = options;
  running_ = true;
  stopping_ = false;
  io_.restart();       // a client may be run again after Close()
  next_retry_s_ = -1;  // the comms thread is not running: no race
  work_.emplace(io_.get_executor());
  asio::post(io_, [this] { connect(); });
  thread_ = std::thread([this] { io_.run(); });
  return true;
}

void MOOSAsyncCommClient::Impl::close(bool flush_first) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
  }
  if (flush_first) flush(1.0);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    connected_ = false;
    link_ = LockStepLink::NotConnected;
  }
  cv_.notify_all();
  asio::post(io_, [this] {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      stopInlineReads(lock);
    }
    boost::system::error_code ec;
    socket_.close(ec);
    resolver_.cancel();
    retry_timer_.cancel();
    heartbeat_timer_.cancel();
    handshake_timer_.cancel();
    pacing_timer_.cancel();
    work_.reset();
    io_.stop();
  });
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  running_ = false;
}

bool MOOSAsyncCommClient::Impl::flush(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(
             lock, seconds(timeout_s),
             [this] { return (outbox_.empty() && !writing_) || !connected_ || stopping_; }) &&
         outbox_.empty() && !writing_;
}

bool MOOSAsyncCommClient::Impl::waitConnected(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, seconds(timeout_s), [this] { return connected_ || poisoned_ || stopping_; });
  return connected_;
}

void MOOSAsyncCommClient::Impl::stamp(CMOOSMsg& m, bool keep_source) {
  if (!keep_source) m.m_sSrc = opt_.name;
  if (m.m_nID != MOOS_ID_SERVER_REQUEST) m.m_nID = next_id_++;
  if (m.m_dfTime < 0) m.m_dfTime = MOOSTime();
}

void MOOSAsyncCommClient::Impl::requestKick() {
  if (kick_pending_ || !connected_) return;
  kick_pending_ = true;
  asio::post(io_, [this] {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      kick_pending_ = false;
    }
    kickWrite();
  });
}

bool MOOSAsyncCommClient::Impl::post(CMOOSMsg& msg, bool keep_id, bool keep_source) {
  if (msg.m_sKey.empty()) return false;
  std::unique_lock<std::mutex> lock(mutex_);
  if (!running_ || stopping_) return false;
  if (!keep_id) msg.m_nID = 0;  // any non-request id: stamp() numbers it
  if (!keep_source) msg.m_sSrc = opt_.name;
  size_t size = msg.GetSizeInBytesWhenSerialised();
  // A message no packet can carry would be refused by the DB again after every reconnect.
  if (size + moos::wire::kPacketHeaderSize + 128 > opt_.max_packet_bytes) return false;
  // Connected: wait for room (the comms thread drains the outbox). Disconnected: the
  // oldest mail gives way, counted, since nobody can drain it.
  cv_.wait(lock, [&] {
    return !connected_ || stopping_ || outbox_.empty() ||
           outbox_bytes_ + size <= opt_.max_outbox_bytes;
  });
  if (stopping_) return false;
  while (!connected_ && !outbox_.empty() && outbox_bytes_ + size > opt_.max_outbox_bytes) {
    outbox_bytes_ -= outbox_.front().GetSizeInBytesWhenSerialised();
    outbox_.pop_front();
    ++dropped_;
  }
  stamp(msg, keep_source);  // numbered only now, so ids follow outbox order among posters
  // A lock-step tick's posts go out in one packet with its LOCKSTEP_DONE: the DB does
  // nothing with them before that answer (the heartbeat still sends strays).
  const bool joined = link_ == LockStepLink::Joined;
  const bool done = joined && msg.m_sKey == lockstep::kDoneVar;
  outbox_.push_back(msg);
  outbox_bytes_ += size;
  if (done)
    writeNow();
  else if (!joined || outbox_bytes_ > kLockStepBatchBytes)
    requestKick();
  return true;
}

// Subscription changes go on the wire only while connected; the record in subs_ is what a
// reconnect restores.
bool MOOSAsyncCommClient::Impl::subscribe(CMOOSMsg msg, bool recorded) {
  if (!recorded) return false;
  if (!connected_ || stopping_) return true;
  stamp(msg);
  outbox_bytes_ += msg.GetSizeInBytesWhenSerialised();
  outbox_.push_back(std::move(msg));
  requestKick();
  return true;
}

bool MOOSAsyncCommClient::Impl::fetch(MOOSMSG_LIST& mail) {
  std::lock_guard<std::mutex> lock(mutex_);
  bool any = !inbox_.empty();
  mail.splice(mail.end(), inbox_);
  inbox_bytes_ = 0;
  if (read_paused_) {
    // Resume the connection that paused; if it has died meanwhile, readMore ignores it.
    read_paused_ = false;
    uint64_t gen = paused_gen_;
    asio::post(io_, [this, gen] { readMore(gen); });
  }
  return any;
}

bool MOOSAsyncCommClient::Impl::serverRequest(const std::string& what, MOOSMSG_LIST& answers,
                                              double timeout_s) {
  {
    // Queued for a later connection, the answer would turn up as stray mail.
    std::lock_guard<std::mutex> lock(mutex_);
    if (!connected_) return false;
  }
  CMOOSMsg q(MOOS_SERVER_REQUEST, what, std::string());
  q.m_nID = MOOS_ID_SERVER_REQUEST;
  if (!post(q, true)) return false;
  auto has_answer = [this] {
    for (const CMOOSMsg& m : inbox_)
      if (m.m_nID == MOOS_ID_SERVER_REQUEST) return true;
    return false;
  };
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + seconds(timeout_s);
  // A lock-step client reads on the caller's thread: the answer comes only by reading.
  while (inline_reads_ && !has_answer() && !stopping_) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    lock.unlock();
    readInline(std::min(left, 0.1));
    lock.lock();
  }
  if (!cv_.wait_until(lock, deadline, [&] { return has_answer() || stopping_; })) return false;
  // All answers come in the one reply packet, which is queued whole, so they are all here.
  for (auto it = inbox_.begin(); it != inbox_.end();) {
    if (it->m_nID == MOOS_ID_SERVER_REQUEST) {
      inbox_bytes_ -= std::min(inbox_bytes_, it->GetSizeInBytesWhenSerialised());
      answers.splice(answers.end(), inbox_, it++);
    } else {
      ++it;
    }
  }
  return !answers.empty();
}

void MOOSAsyncCommClient::Impl::connect() {
  uint64_t gen = ++gen_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || poisoned_) return;
  }
  resolver_.async_resolve(
      opt_.host, std::to_string(opt_.port),
      [this, gen](const boost::system::error_code& ec, tcp::resolver::results_type results) {
        if (gen != gen_) return;
        if (ec) return fail(gen, "cannot resolve " + opt_.host + ": " + ec.message());
        asio::async_connect(
            socket_, results,
            [this, gen](const boost::system::error_code& ec2, const tcp::endpoint&) {
              if (gen != gen_) return;
              if (ec2) return fail(gen, "");  // DB not up (yet): retry quietly
              boost::system::error_code ignored;
              socket_.set_option(tcp::no_delay(true), ignored);
              // Skew is reset before the handshake stamps its time (§4.1 step 2).
              SetMOOSSkew(0);
              CMOOSMsg hello(MOOS_DATA, "asynchronous", opt_.name, MOOSLocalTime());
              std::vector<CMOOSMsg> one{hello};
              write_buf_ = moos::wire::banner() + moos::wire::encodePacket(one);
              awaiting_welcome_ = true;
              read_buf_.clear();
              handshake_timer_.expires_after(seconds(opt_.handshake_timeout_s));
              handshake_timer_.async_wait([this, gen](const boost::system::error_code& e) {
                if (!e && gen == gen_ && awaiting_welcome_) fail(gen, "no welcome from the DB");
              });
              asio::async_write(socket_, asio::buffer(write_buf_),
                                [this, gen](const boost::system::error_code& e, size_t) {
                                  if (gen != gen_) return;
                                  if (e) return fail(gen, "handshake: " + e.message());
                                  readMore(gen);
                                });
            });
      });
}

void MOOSAsyncCommClient::Impl::scheduleRetry() {
  // Backoff: reconnect_initial_s, doubling, capped at reconnect_interval_s.
  const double cap = std::max(0.0, opt_.reconnect_interval_s);
  if (next_retry_s_ < 0) next_retry_s_ = std::min(cap, std::max(0.0, opt_.reconnect_initial_s));
  const double delay = next_retry_s_;
  next_retry_s_ = std::min(cap, std::max(delay * 2, 0.001));
  retry_timer_.expires_after(seconds(delay));
  retry_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) connect();
  });
}

void MOOSAsyncCommClient::Impl::fail(uint64_t gen, const std::string& why) {
  if (gen != gen_) return;
  ++gen_;  // invalidates every handler of this connection
  bool was_connected = false;
  {
    // Down before the socket closes: writeNow() and readInline() use it only while connected.
    std::unique_lock<std::mutex> lock(mutex_);
    was_connected = connected_;
    connected_ = false;
    link_ = LockStepLink::NotConnected;
    stopInlineReads(lock);
  }
  boost::system::error_code ignored;
  socket_.close(ignored);
  handshake_timer_.cancel();
  heartbeat_timer_.cancel();
  pacing_timer_.cancel();
  awaiting_welcome_ = false;
  read_buf_.clear();
  bool retry = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // A failed write may not have reached the DB: send it again after reconnecting.
    for (auto it = inflight_.rbegin(); it != inflight_.rend(); ++it) {
      outbox_bytes_ += it->GetSizeInBytesWhenSerialised();
      outbox_.push_front(std::move(*it));
    }
    inflight_.clear();
    writing_ = false;
    read_paused_ = false;
    retry = !stopping_ && !poisoned_;
  }
  cv_.notify_all();
  if (was_connected) {
    say("MOOS client " + opt_.name + ": connection to " + opt_.host + ":" +
        std::to_string(opt_.port) + " lost" + (why.empty() ? "" : " (" + why + ")"));
    owner_.FireDisconnect();
  } else if (!why.empty() && why != last_failure_) {
    say("MOOS client " + opt_.name + ": " + why);  // once, not at every retry
  }
  last_failure_ = why;
  if (retry) scheduleRetry();
}

void MOOSAsyncCommClient::Impl::readMore(uint64_t gen) {
  if (gen != gen_) return;
  socket_.async_read_some(asio::buffer(chunk_),
                          [this, gen](const boost::system::error_code& ec, size_t n) {
                            if (gen != gen_) return;
                            if (ec) return fail(gen, ec == asio::error::eof ? "" : ec.message());
                            onRead(gen, n);
                          });
}

void MOOSAsyncCommClient::Impl::onRead(uint64_t gen, size_t n) {
  read_buf_.append(chunk_.data(), n);
  size_t offset = 0;
  while (true) {
    uint32_t total = 0;
    std::string why;
    std::string_view rest(read_buf_.data() + offset, read_buf_.size() - offset);
    auto status = moos::wire::framePacket(rest, opt_.max_packet_bytes, total, why);
    if (status == moos::wire::FrameStatus::Bad) return fail(gen, "bad packet from DB: " + why);
    if (status == moos::wire::FrameStatus::NeedMore) {
      if (total > 0) read_buf_.reserve(offset + total);
      break;
    }
    std::vector<CMOOSMsg> msgs;
    if (!moos::wire::decodePacket(rest.substr(0, total), msgs, why))
      return fail(gen, "bad packet from DB: " + why);
    offset += total;
    if (awaiting_welcome_) {
      if (!handleWelcome(msgs)) return;
      if (gen != gen_) return;
    } else {
      handlePacket(msgs);
    }
  }
  read_buf_.erase(0, offset);
  bool paused = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (link_ == LockStepLink::Joined && connected_) {
      // Joined a lock-step clock: the app thread reads from here on, starting with the part
      // of a packet already in.
      inline_reads_ = true;
      inline_buf_ = std::move(read_buf_);
      read_buf_.clear();
      return;
    }
    // A full inbox stops reading until the app fetches: TCP holds the rest, nothing is lost.
    if (inbox_bytes_ > opt_.max_inbox_bytes) {
      read_paused_ = paused = true;
      paused_gen_ = gen;
    }
  }
  if (!paused) readMore(gen);
}

bool MOOSAsyncCommClient::Impl::handleWelcome(const std::vector<CMOOSMsg>& msgs) {
  awaiting_welcome_ = false;
  handshake_timer_.cancel();
  uint64_t gen = gen_;
  if (msgs.empty()) {
    fail(gen, "empty welcome from the DB");
    return false;
  }
  const CMOOSMsg& w = msgs.front();
  if (w.m_cMsgType == MOOS_POISON) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      poisoned_ = true;
      poison_reason_ = w.m_sVal;
    }
    std::fprintf(stderr, "MOOS client %s: the DB refused the connection: %s\n", opt_.name.c_str(),
                 w.m_sVal.c_str());
    fail(gen, "");
    return false;
  }
  next_retry_s_ = -1;  // connected: a later loss retries quickly again
  db_async_ = MOOSStrCmp(w.m_sVal, "asynchronous");
  std::string host = tokStringParse(w.m_sSrcAux, "hostname", ',', '=');
  bool same_host = !host.empty() && host == localHostName();
  // A lock-step DB's clock has no relation to ours: nothing to correct.
  const bool db_lockstep = tokStringParse(w.m_sSrcAux, lockstep::kWelcomeToken, ',', '=') == "true";
  skew_.reset(w.m_dfVal, opt_.skew_correction && !same_host && !db_lockstep);
  SetMOOSSkew(skew_.skew());
  write_pacing_s_ = 0;
  paced_until_real_ = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_timing_real_ = 0;  // so the first packet carries a TIMING
    community_ = w.m_sOriginatingCommunity;
    db_host_ = host;
  }
  say("MOOS client " + opt_.name + ": connected to " + opt_.host + ":" + std::to_string(opt_.port) +
      " (community " + community_ + ")");
  // The callback runs before the client counts as connected, so whatever it registers is
  // recorded and goes out with the rest below, and WaitUntilConnected() returns after it.
  owner_.FireConnect();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connected_ = true;
    connected_gen_ = gen_;
    // The record of subscriptions is authoritative: drop stale subscription messages and
    // put the full set in front of the mail that waited for the connection.
    for (auto it = outbox_.begin(); it != outbox_.end();) {
      if (isSubscriptionMessage(*it)) {
        outbox_bytes_ -= it->GetSizeInBytesWhenSerialised();
        it = outbox_.erase(it);
      } else {
        ++it;
      }
    }
    std::vector<CMOOSMsg> regs = subs_.registrationMessages(opt_.name);
    for (auto it = regs.rbegin(); it != regs.rend(); ++it) {
      stamp(*it);
      outbox_bytes_ += it->GetSizeInBytesWhenSerialised();
      outbox_.push_front(std::move(*it));
    }
    // The join leads the first packet: the DB decides by that packet what a client is.
    const bool joining = db_lockstep && opt_.lockstep_period > 0;
    link_ = joining ? LockStepLink::Joined : LockStepLink::WallClock;
    if (joining) {
      CMOOSMsg join(MOOS_NOTIFY, lockstep::kJoinVar, opt_.lockstep_period);
      stamp(join);
      outbox_bytes_ += join.GetSizeInBytesWhenSerialised();
      outbox_.push_front(std::move(join));
    }
  }
  cv_.notify_all();
  // Any mail after the welcome in the same packet is ordinary mail.
  if (msgs.size() > 1) {
    std::vector<CMOOSMsg> rest(msgs.begin() + 1, msgs.end());
    handlePacket(rest);
  }
  heartbeat(gen);  // its first turn sends the TIMING and whatever waited
  return true;
}

void MOOSAsyncCommClient::Impl::handlePacket(std::vector<CMOOSMsg>& msgs) {
  if (msgs.empty()) return;
  const CMOOSMsg& first = msgs.front();
  double now = MOOSLocalTime();
  size_t skip = 0;
  if (first.m_cMsgType == MOOS_TIMING) {
    SetMOOSSkew(skew_.addSample(first.m_dfTime, first.m_dfVal, now));
    if (db_async_) write_pacing_s_ = first.m_dfVal2 > 0 ? first.m_dfVal2 : 0;
    skip = 1;
  } else if (first.m_cMsgType == MOOS_NULL_MSG) {
    // An old DB: assume a symmetric delay, which makes the measurement exactly 0 (§8.2).
    double tx = first.m_dfVal;
    SetMOOSSkew(skew_.addSample(tx + (tx - now), tx, now));
    skip = 1;
  }
  bool any = false;
  // A lock-step app acts on its mail only at a tick: mail without one need not wake it.
  const bool joined = link_ == LockStepLink::Joined;
  bool wake = !joined;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = skip; i < msgs.size(); ++i) {
      CMOOSMsg& m = msgs[i];
      if (m.m_cMsgType == MOOS_NULL_MSG || m.m_cMsgType == MOOS_TIMING) continue;
      if (joined && m.m_sKey == lockstep::kTickVar) wake = true;
      inbox_bytes_ += m.GetSizeInBytesWhenSerialised();
      inbox_.push_back(std::move(m));
      any = true;
    }
  }
  if (any) {
    cv_.notify_all();
    if (wake) owner_.FireMail();
  }
}

bool MOOSAsyncCommClient::Impl::fillPacket(double now_real, bool honour_pacing) {
  if (writing_ || !connected_) return false;
  bool timing = now_real - last_timing_real_ >= kHeartbeatPeriod;
  if (outbox_.empty() && !timing) return false;
  if (honour_pacing && now_real < paced_until_real_ && !timing)
    return false;  // the pacing timer kicks again
  write_buf_.clear();
  moos::wire::PacketWriter packet(write_buf_);
  if (timing) {
    // TIMING leads the packet and carries the local clock without skew (§3.6).
    CMOOSMsg t(MOOS_TIMING, "_async_timing", 0.0, MOOSLocalTime());
    packet.add(t);
    last_timing_real_ = now_real;
  }
  // The whole outbox as one packet, up to the packet size the DB accepts.
  size_t budget = std::max<size_t>(opt_.max_packet_bytes, 1024) - 512;
  size_t used = 0;
  while (!outbox_.empty()) {
    size_t size = outbox_.front().GetSizeInBytesWhenSerialised();
    if (!inflight_.empty() && used + size > budget) break;
    used += size;
    outbox_bytes_ -= size;
    packet.add(outbox_.front());
    inflight_.push_back(std::move(outbox_.front()));
    outbox_.pop_front();
  }
  packet.finish();
  writing_ = true;
  return true;
}

void MOOSAsyncCommClient::Impl::kickWrite() {
  double now_real = MOOSRealTime();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fillPacket(now_real, true)) return;
  }
  cv_.notify_all();  // room in the outbox for waiting posters
  uint64_t gen = gen_;
  asio::async_write(socket_, asio::buffer(write_buf_),
                    [this, gen](const boost::system::error_code& ec, size_t) { written(gen, ec); });
}

// Lock-step: the app thread writes its tick's packet (the posts and LOCKSTEP_DONE) itself,
// which spares waking the comms thread on every tick's way out; the comms thread finishes
// what the socket does not take at once. fail() marks the connection down under the lock
// before it closes the socket, so the descriptor is the connection's while we hold it.
void MOOSAsyncCommClient::Impl::writeNow() {
  if (!fillPacket(MOOSRealTime(), false)) return;  // a write in flight takes it up when done
  const ssize_t n = ::send(socket_.native_handle(), write_buf_.data(), write_buf_.size(),
                           MSG_NOSIGNAL | MSG_DONTWAIT);
  const size_t sent = n > 0 ? static_cast<size_t>(n) : 0;
  cv_.notify_all();  // room in the outbox; Flush() may be waiting for the write
  if (sent == write_buf_.size()) {
    inflight_.clear();
    writing_ = false;
    return;
  }
  const uint64_t gen = connected_gen_;
  asio::post(io_, [this, gen, sent] {
    if (gen != gen_) return;
    asio::async_write(
        socket_, asio::buffer(write_buf_.data() + sent, write_buf_.size() - sent),
        [this, gen](const boost::system::error_code& ec, size_t) { written(gen, ec); });
  });
}

void MOOSAsyncCommClient::Impl::stopInlineReads(std::unique_lock<std::mutex>& lock) {
  inline_reads_ = false;
  if (reading_inline_) {
    // Wakes the reader's poll; it lets go of the descriptor before we close it.
    ::shutdown(socket_.native_handle(), SHUT_RDWR);
    cv_.wait(lock, [this] { return !reading_inline_; });
  }
  inline_buf_.clear();
}

std::optional<size_t> MOOSAsyncCommClient::Impl::readInline(double timeout_s) {
  int fd = -1;
  uint64_t gen = 0;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!inline_reads_ || !connected_) return std::nullopt;
    if (reading_inline_) {  // another thread reads: its mail reaches the inbox
      cv_.wait_for(lock, seconds(timeout_s), [this] { return !reading_inline_; });
      return 0;
    }
    reading_inline_ = true;
    fd = socket_.native_handle();
    gen = connected_gen_;
  }
  pollfd p{fd, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1000)));
  std::string why;
  bool lost = false;
  size_t queued = 0;
  if (ready > 0) {
    const ssize_t n = ::recv(fd, chunk_.data(), chunk_.size(), MSG_DONTWAIT);
    if (n == 0) {
      lost = true;
    } else if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        lost = true;
        why = std::strerror(errno);
      }
    } else {
      inline_buf_.append(chunk_.data(), static_cast<size_t>(n));
      lost = !takeInlinePackets(queued, why);
      if (lost) why = "bad packet from DB: " + why;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reading_inline_ = false;
  }
  cv_.notify_all();
  if (lost) asio::post(io_, [this, gen, why] { fail(gen, why); });
  return queued;
}

bool MOOSAsyncCommClient::Impl::takeInlinePackets(size_t& queued, std::string& why) {
  size_t offset = 0;
  while (true) {
    uint32_t total = 0;
    std::string_view rest(inline_buf_.data() + offset, inline_buf_.size() - offset);
    auto status = moos::wire::framePacket(rest, opt_.max_packet_bytes, total, why);
    if (status == moos::wire::FrameStatus::Bad) return false;
    if (status == moos::wire::FrameStatus::NeedMore) break;
    std::vector<CMOOSMsg> msgs;
    if (!moos::wire::decodePacket(rest.substr(0, total), msgs, why)) return false;
    offset += total;
    std::lock_guard<std::mutex> lock(mutex_);
    // TIMING echoes and NULLs carry no mail; a lock-step client corrects no skew.
    for (CMOOSMsg& m : msgs) {
      if (m.m_cMsgType == MOOS_NULL_MSG || m.m_cMsgType == MOOS_TIMING) continue;
      inbox_bytes_ += m.GetSizeInBytesWhenSerialised();
      inbox_.push_back(std::move(m));
      ++queued;
    }
  }
  inline_buf_.erase(0, offset);
  if (queued) cv_.notify_all();
  return true;
}

void MOOSAsyncCommClient::Impl::written(uint64_t gen, const boost::system::error_code& ec) {
  if (gen != gen_) return;
  if (ec) return fail(gen, "write: " + ec.message());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    inflight_.clear();
    writing_ = false;
  }
  cv_.notify_all();
  // The DB may ask for consolidation (TIMING echo dval2); honour it.
  if (write_pacing_s_ > 0) {
    paced_until_real_ = MOOSRealTime() + write_pacing_s_;
    pacing_timer_.expires_after(seconds(write_pacing_s_));
    pacing_timer_.async_wait([this, gen](const boost::system::error_code& e) {
      if (!e && gen == gen_) kickWrite();
    });
  } else {
    kickWrite();
  }
}

void MOOSAsyncCommClient::Impl::heartbeat(uint64_t gen) {
  if (gen != gen_) return;
  kickWrite();
  heartbeat_timer_.expires_after(kHeartbeatCheck);
  heartbeat_timer_.async_wait([this, gen](const boost::system::error_code& ec) {
    if (!ec) heartbeat(gen);
  });
}

// ---------------------------------------------------------------------------------------

MOOSAsyncCommClient::MOOSAsyncCommClient() : impl_(std::make_unique<Impl>(*this)) {}

MOOSAsyncCommClient::~MOOSAsyncCommClient() { impl_->close(true); }

bool MOOSAsyncCommClient::Run(const MOOSClientOptions& options) { return impl_->start(options); }

bool MOOSAsyncCommClient::Run(const std::string& host, int port, const std::string& name) {
  MOOSClientOptions o;
  o.host = host;
  o.port = port;
  o.name = name;
  return Run(o);
}

bool MOOSAsyncCommClient::Flush(double timeout_s) { return impl_->flush(timeout_s); }
void MOOSAsyncCommClient::Close(bool flush) { impl_->close(flush); }
bool MOOSAsyncCommClient::WaitUntilConnected(double timeout_s) {
  return impl_->waitConnected(timeout_s);
}

bool MOOSAsyncCommClient::IsPoisoned() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->poisoned_;
}

std::string MOOSAsyncCommClient::GetPoisonReason() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->poison_reason_;
}

std::string MOOSAsyncCommClient::GetDBHostName() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->db_host_;
}

size_t MOOSAsyncCommClient::GetDroppedOutboxCount() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->dropped_;
}

bool MOOSAsyncCommClient::Post(CMOOSMsg& msg) { return impl_->post(msg); }

bool MOOSAsyncCommClient::PostKeepingSource(CMOOSMsg& msg) { return impl_->post(msg, false, true); }

bool MOOSAsyncCommClient::Register(const std::string& var, double interval) {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  bool ok = impl_->subs_.add(var, interval);
  return impl_->subscribe(SubscriptionSet::registerMessage(var, interval), ok);
}

bool MOOSAsyncCommClient::Register(const std::string& var_pattern, const std::string& app_pattern,
                                   double interval) {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  bool ok = impl_->subs_.add(var_pattern, app_pattern, interval);
  return impl_->subscribe(
      SubscriptionSet::wildcardMessage(var_pattern, app_pattern, interval, impl_->opt_.name, true),
      ok);
}

bool MOOSAsyncCommClient::UnRegister(const std::string& var) {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  bool had = impl_->subs_.remove(var);
  return impl_->subscribe(SubscriptionSet::unregisterMessage(var), had);
}

bool MOOSAsyncCommClient::UnRegister(const std::string& var_pattern,
                                     const std::string& app_pattern) {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  bool had = impl_->subs_.remove(var_pattern, app_pattern);
  return impl_->subscribe(
      SubscriptionSet::wildcardMessage(var_pattern, app_pattern, 0, impl_->opt_.name, false), had);
}

bool MOOSAsyncCommClient::Fetch(MOOSMSG_LIST& mail) { return impl_->fetch(mail); }

std::optional<size_t> MOOSAsyncCommClient::ReadMailInline(double timeout_s) {
  return impl_->readInline(timeout_s);
}

bool MOOSAsyncCommClient::HasMail() const { return impl_->hasMail(); }

bool MOOSAsyncCommClient::ServerRequest(const std::string& what, MOOSMSG_LIST& answers,
                                        double timeout_s) {
  return impl_->serverRequest(what, answers, timeout_s);
}

bool MOOSAsyncCommClient::IsConnected() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->connected_;
}

MOOSComms::LockStepLink MOOSAsyncCommClient::GetLockStepLink() const { return impl_->link_.load(); }

std::string MOOSAsyncCommClient::GetCommunityName() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->community_;
}

std::string MOOSAsyncCommClient::GetMOOSName() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->opt_.name;
}
