// The event loop: accept, read, dispatch to the core, write, timers (spec §3-§6). Every
// connection lives in `connections_` until it is closed; async handlers hold a shared_ptr
// so a connection outlives its last pending operation. Nothing here blocks: handshakes of
// all new connections proceed side by side, and a peer that stops reading only fills its
// own bounded outbox.
#include "DBServer.h"

#include <boost/asio.hpp>
#include <chrono>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "InputBuffer.h"
#include "MOOSTime.h"
#include "PacketDecoder.h"
#include "WireCodec.h"

namespace moos::db {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {
constexpr size_t kReadChunk = 64u << 10;        // minimum free space offered to each read
constexpr double kSweepSeconds = 0.1;           // time-out checks
constexpr double kClosingGraceSeconds = 2.0;    // how long a POISONed peer may linger
constexpr size_t kIdleBufferKeep = 256u << 10;  // read buffer kept between big packets
constexpr double kStallSeconds = 0.25;          // no write progress this long = not reading
constexpr uint32_t kDirectReadFrom = DBCore::kShareValuesFrom;  // see startDirectRead

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
}  // namespace

class Connection;

class DBServer::Impl {
 public:
  Impl(DBServerOptions options, std::function<void(const std::string&)> log)
      : options_(std::move(options)),
        log_(std::move(log)),
        core_(coreOptions()),
        acceptor_(io_),
        sweep_(io_),
        status_(io_),
        signals_(io_, SIGINT, SIGTERM) {}

  int listen(std::string& error);
  void run();
  void stop() {
    asio::post(io_, [this] { shutdown(); });
  }

  // Called at the end of every handler that may have produced mail or cut-offs.
  void flushAll();
  void admitted(ClientId id, const std::shared_ptr<Connection>& c) { serving_[id] = c; }
  // Back-pressure (docs/moosdb.md): while a client that is still reading has more than half
  // its queue bound pending, no further input is read from anyone, so a slow reader costs
  // publishers speed instead of losing mail. A client that has made no write progress for
  // kStallSeconds no longer holds others back; its queue then runs into the bound.
  void reviewCongestion(Connection* c);
  bool readsPaused() const { return !congested_.empty(); }
  void pauseReading(const std::shared_ptr<Connection>& c) { paused_.push_back(c); }
  void resumeAll();
  void closed(Connection* c, ClientId id);
  void log(const std::string& line) { log_(line); }

  DBCore& core() { return core_; }
  const DBServerOptions& options() const { return options_; }
  size_t maxPacket() const { return options_.max_message_size + wire::kPacketHeaderSize; }

 private:
  DBCoreOptions coreOptions() {
    DBCoreOptions o = options_.core;
    if (!o.log) o.log = log_;
    return o;
  }
  void accept();
  void runBusyPolling();
  void scheduleSweep();
  void scheduleStatus();
  void shutdown();

  DBServerOptions options_;
  std::function<void(const std::string&)> log_;
  DBCore core_;
  asio::io_context io_{1};
  tcp::acceptor acceptor_;
  asio::steady_timer sweep_;
  asio::steady_timer status_;
  asio::signal_set signals_;
  std::unordered_map<Connection*, std::shared_ptr<Connection>> connections_;
  std::unordered_map<ClientId, std::weak_ptr<Connection>> serving_;
  std::unordered_set<Connection*> congested_;
  std::vector<std::weak_ptr<Connection>> paused_;
  std::vector<ClientId> dirty_scratch_;
  std::vector<std::pair<ClientId, std::string>> cut_scratch_;
  bool flushing_ = false;
  bool stopping_ = false;

  friend class Connection;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(DBServer::Impl& server, tcp::socket socket)
      : server_(server), socket_(std::move(socket)), accepted_(Clock::now()) {
    boost::system::error_code ec;
    socket_.set_option(tcp::no_delay(true), ec);
    auto ep = socket_.remote_endpoint(ec);
    peer_ = ec ? "unknown peer" : ep.address().to_string() + ":" + std::to_string(ep.port());
    last_heard_ = last_progress_ = accepted_;
  }

  void start() { read(); }

  // Writes everything the core has ready, unless a write is in flight: its completion picks
  // up whatever accumulated meanwhile, so a busy client gets its backlog in one write.
  // write_some rather than write so that partial progress is seen (back-pressure, stalls).
  void flush() {
    if (writing_ || closed_ || stage_ != Stage::Serving) return;
    if (out_off_ == out_size_) {
      out_.clear();
      out_off_ = 0;
      server_.core().takeReady(id_, out_);
      out_size_ = out_.size();
      // Everything before was written, so a stall can only be measured from here on.
      if (out_size_) last_progress_ = Clock::now();
    }
    server_.reviewCongestion(this);
    if (out_off_ == out_size_) return;
    gather();
    writing_ = true;
    auto self = shared_from_this();
    socket_.async_write_some(iov_, [self](const boost::system::error_code& ec, size_t n) {
      self->writing_ = false;
      if (ec) {
        self->close("write failed: " + ec.message());
      } else {
        self->out_off_ += n;
        self->last_progress_ = Clock::now();
        self->flush();
      }
      self->server_.flushAll();
    });
  }

  // Bytes owed to the client: the part of the current write not yet taken by the socket
  // plus what the core still holds.
  size_t pending() const {
    const DBClient* c = server_.core().client(id_);
    return (out_size_ - out_off_) + (c ? c->outbox.bytes() : 0);
  }
  bool progressing() const { return secondsSince(last_progress_) < kStallSeconds; }
  bool serving() const { return stage_ == Stage::Serving && !closed_; }

  void resumeReading() {
    if (!paused_) return;
    paused_ = false;
    last_heard_ = Clock::now();  // a paused client was not silent; we were not listening
    read();
  }

  // Closes the connection and forgets the client; `why` goes to the log.
  void close(const std::string& why) {
    if (closed_) return;
    closed_ = true;
    server_.log("closing " + describe() + ": " + why);
    boost::system::error_code ec;
    socket_.shutdown(tcp::socket::shutdown_both, ec);
    socket_.close(ec);
    server_.closed(this, id_);
  }

  // Periodic check (real time): handshake deadline, silent client, lingering POISONed peer.
  void sweep() {
    if (closed_) return;
    const auto& o = server_.options();
    if (stage_ == Stage::Banner || stage_ == Stage::Handshake) {
      if (secondsSince(accepted_) > o.handshake_timeout)
        close(stage_ == Stage::Banner ? "no banner within the handshake time-out"
                                      : "no handshake within the handshake time-out");
    } else if (stage_ == Stage::Serving) {
      if (!paused_ && secondsSince(last_heard_) > o.client_timeout)
        close("silent for more than " + std::to_string(o.client_timeout) + " s");

    } else if (secondsSince(last_heard_) > kClosingGraceSeconds) {
      close("refused peer did not disconnect");
    }
  }

 private:
  enum class Stage { Banner, Handshake, Serving, Refused };

  // The unwritten rest of out_ as a writev list: encoded bytes with the shared values
  // spliced in (at most kMaxIov entries; the next write continues where this one stops).
  void gather() {
    static constexpr size_t kMaxIov = 64;
    iov_.clear();
    size_t skip = out_off_;
    auto add = [&](const char* p, size_t n) {
      if (skip >= n) {
        skip -= n;
        return;
      }
      iov_.emplace_back(p + skip, n - skip);
      skip = 0;
    };
    size_t from = 0;
    for (const SharedPiece& piece : out_.pieces) {
      if (iov_.size() + 2 > kMaxIov) return;
      add(out_.bytes.data() + from, piece.at - from);
      add(piece.data->data(), piece.data->size());
      from = piece.at;
    }
    add(out_.bytes.data() + from, out_.bytes.size() - from);
  }

  std::string describe() const {
    return name_.empty() ? peer_ : "\"" + name_ + "\" (" + peer_ + ")";
  }

  void read() {
    if (closed_) return;
    if (stage_ == Stage::Serving && server_.readsPaused()) {
      paused_ = true;
      server_.pauseReading(shared_from_this());
      return;
    }
    // The replies go out before the next read is started: Asio tries that read at once, and
    // the system call (which finds nothing, as a rule) would delay them.
    auto self = shared_from_this();
    auto then = [self](bool more) {
      self->server_.flushAll();
      if (more) self->read();
    };
    if (direct_) {
      std::string& value = direct_msg_.m_sVal;
      socket_.async_read_some(
          asio::buffer(value.data() + direct_filled_, value.size() - direct_filled_),
          [self, then](const boost::system::error_code& ec, size_t n) {
            then(self->onDirectRead(ec, n));
          });
      return;
    }
    // Storage grown for a big packet goes back once it is consumed (no read is pending now),
    // so idle clients do not each hold their largest packet's worth of memory.
    in_.shrinkIfIdle(kIdleBufferKeep);
    in_.reserve(kReadChunk, want_);
    socket_.async_read_some(
        asio::buffer(in_.tail(), in_.freeSpace()),
        [self, then](const boost::system::error_code& ec, size_t n) { then(self->onRead(ec, n)); });
  }

  // Each returns whether to read on.
  bool onRead(const boost::system::error_code& ec, size_t n) {
    if (closed_) return false;
    if (ec) {
      close(ec == asio::error::eof ? "peer closed the connection" : "read failed: " + ec.message());
      return false;
    }
    in_.filled(n);
    last_heard_ = Clock::now();
    batch_time_ = server_.core().now();
    if (stage_ == Stage::Refused)
      in_.clear();  // a refused peer's bytes are read only to notice its EOF
    else
      consume();
    return !closed_;
  }

  bool onDirectRead(const boost::system::error_code& ec, size_t n) {
    if (closed_) return false;
    if (ec) {
      close(ec == asio::error::eof ? "peer closed the connection" : "read failed: " + ec.message());
      return false;
    }
    last_heard_ = Clock::now();
    direct_filled_ += n;
    if (direct_filled_ == direct_msg_.m_sVal.size()) {
      direct_ = false;
      server_.core().handlePacket(id_, std::span<CMOOSMsg>(&direct_msg_, 1), server_.core().now());
    }
    return true;
  }

  // A large packet of one message whose value ends it (the usual shape of a big binary
  // NOTIFY) has its value read straight into the buffer the store keeps, instead of into
  // the input buffer and then copied out by decoding: one pass over the bytes fewer.
  // Called once the packet's size is known but not all of it is in; anything else is left
  // to the ordinary path, which decodes strictly once the packet is complete.
  void startDirectRead(std::string_view pending, uint32_t total) {
    size_t value_at = 0;
    if (!wire::frameSingleValue(pending, total, direct_msg_, value_at)) return;
    server_.core().prepareValueBuffer(direct_msg_.m_sVal, total - value_at);
    direct_filled_ = pending.size() - value_at;  // less than the value: the packet is not in
    std::memcpy(direct_msg_.m_sVal.data(), pending.data() + value_at, direct_filled_);
    in_.consume(pending.size());
    want_ = 0;
    direct_ = true;
  }

  // Handles every complete unit (banner, packet) in the buffer.
  void consume() {
    while (!closed_ && stage_ != Stage::Refused) {
      std::string_view pending = in_.pending();
      if (stage_ == Stage::Banner) {
        // Exactly 32 bytes, however many segments they arrive in.
        if (pending.size() < wire::kBannerSize) return;
        if (!wire::bannerAccepted(pending.substr(0, wire::kBannerSize))) {
          close("wrong protocol banner");
          return;
        }
        in_.consume(wire::kBannerSize);
        stage_ = Stage::Handshake;
        continue;
      }
      uint32_t total = 0;
      std::string why;
      switch (wire::framePacket(pending, server_.maxPacket(), total, why)) {
        case wire::FrameStatus::Bad:
          close(why);
          return;
        case wire::FrameStatus::NeedMore:
          want_ = total;  // room for the whole packet on the next read
          if (stage_ == Stage::Serving && total >= kDirectReadFrom) startDirectRead(pending, total);
          return;
        case wire::FrameStatus::Complete:
          break;
      }
      want_ = 0;
      if (!decoder_.decode(pending.substr(0, total), why)) {
        close("undecodable packet: " + why);
        return;
      }
      in_.consume(total);
      if (stage_ == Stage::Handshake)
        handshake();
      else
        server_.core().handlePacket(id_, decoder_.messages(), batch_time_);
    }
  }

  void handshake() {
    auto decoded = decoder_.messages();
    const std::vector<CMOOSMsg> hello(decoded.begin(), decoded.end());
    DBCore::Admission a = server_.core().admit(hello);
    if (!a.id) {
      server_.log("refusing " + peer_ + ": " + a.refusal);
      stage_ = Stage::Refused;
      refusal_ = std::move(a.poison_packet);
      writing_ = true;
      auto self = shared_from_this();
      // Send the POISON, then half-close and wait (briefly, see sweep) for the peer's EOF
      // so the POISON is not destroyed by a reset.
      asio::async_write(socket_, asio::buffer(refusal_),
                        [self](const boost::system::error_code& ec, size_t) {
                          self->writing_ = false;
                          boost::system::error_code ignored;
                          if (ec)
                            self->close("write failed: " + ec.message());
                          else
                            self->socket_.shutdown(tcp::socket::shutdown_send, ignored);
                        });
      return;
    }
    id_ = a.id;
    name_ = hello.front().m_sVal;
    stage_ = Stage::Serving;
    const DBClient* c = server_.core().client(id_);
    server_.log("connected " + describe() + (c && c->async ? " (asynchronous)" : " (synchronous)"));
    server_.admitted(id_, shared_from_this());
  }

  DBServer::Impl& server_;
  tcp::socket socket_;
  std::string peer_;
  std::string name_;
  ClientId id_ = 0;
  Stage stage_ = Stage::Banner;
  bool closed_ = false;
  bool writing_ = false;
  bool paused_ = false;
  Clock::time_point accepted_;
  Clock::time_point last_progress_;
  Clock::time_point last_heard_;
  InputBuffer in_;
  size_t want_ = 0;           // size of the packet being received, once its prefix is in
  bool direct_ = false;       // receiving the value of direct_msg_ straight into it
  CMOOSMsg direct_msg_;       // that packet's message, value buffer sized to the value
  size_t direct_filled_ = 0;  // bytes of the value received so far
  double batch_time_ = 0;     // DB time of the read being consumed
  PacketDecoder decoder_;
  OutboundBatch out_;    // being written
  size_t out_size_ = 0;  // its wire size
  size_t out_off_ = 0;   // bytes of it written so far
  std::vector<asio::const_buffer> iov_;
  std::string refusal_;  // the POISON for a refused peer
};

int DBServer::Impl::listen(std::string& error) {
  boost::system::error_code ec;
  auto address = asio::ip::make_address(options_.host, ec);
  if (ec) {
    error = "bad listen address \"" + options_.host + "\": " + ec.message();
    return 0;
  }
  tcp::endpoint ep(address, static_cast<unsigned short>(options_.port));
  acceptor_.open(ep.protocol(), ec);
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(ep, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    error = "cannot listen on " + options_.host + ":" + std::to_string(options_.port) + ": " +
            ec.message();
    return 0;
  }
  return acceptor_.local_endpoint().port();
}

void DBServer::Impl::accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    if (stopping_) return;
    if (ec) {
      // Out of descriptors and the like: say so and try again shortly instead of spinning.
      log("accept failed: " + ec.message());
      auto retry = std::make_shared<asio::steady_timer>(io_, std::chrono::milliseconds(100));
      retry->async_wait([this, retry](const boost::system::error_code&) { accept(); });
      return;
    }
    auto c = std::make_shared<Connection>(*this, std::move(socket));
    connections_[c.get()] = c;
    c->start();
    accept();
  });
}

void DBServer::Impl::scheduleSweep() {
  sweep_.expires_after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kSweepSeconds)));
  sweep_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopping_) return;
    std::vector<std::shared_ptr<Connection>> all;
    all.reserve(connections_.size());
    for (auto& [p, c] : connections_) all.push_back(c);
    for (auto& c : all) c->sweep();
    // A congested client that stopped making progress releases the others here.
    std::vector<Connection*> congested(congested_.begin(), congested_.end());
    for (Connection* c : congested) reviewCongestion(c);
    core_.lockStepPoll(secondsSince(Clock::time_point()));
    flushAll();
    scheduleSweep();
  });
}

void DBServer::Impl::scheduleStatus() {
  // A lock-step DB refreshes them on its own clock (DBLockStep.cpp).
  if (core_.lockStep()) return;
  // The refresh period is in MOOS time, so it shrinks with the warp (spec §8.3).
  const double real = options_.status_period / GetMOOSTimeWarp();
  status_.expires_after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(real)));
  status_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopping_) return;
    core_.publishStatus();
    flushAll();
    scheduleStatus();
  });
}

void DBServer::Impl::flushAll() {
  if (flushing_) return;
  flushing_ = true;
  for (;;) {
    cut_scratch_.clear();
    core_.takeCutOff(cut_scratch_);
    for (auto& [id, why] : cut_scratch_) {
      auto it = serving_.find(id);
      if (it == serving_.end()) continue;
      if (auto c = it->second.lock()) c->close(why);
    }
    dirty_scratch_.clear();
    core_.takeDirty(dirty_scratch_);
    if (dirty_scratch_.empty() && cut_scratch_.empty()) break;
    for (ClientId id : dirty_scratch_) {
      auto it = serving_.find(id);
      if (it == serving_.end()) continue;
      if (auto c = it->second.lock()) c->flush();
    }
  }
  flushing_ = false;
}

void DBServer::Impl::reviewCongestion(Connection* c) {
  const size_t high = options_.core.max_client_queue / 2;
  const size_t low = options_.core.max_client_queue / 4;
  const size_t pending = c->pending();
  const bool was = congested_.count(c) > 0;
  const bool now = c->serving() && c->progressing() && (pending > high || (was && pending > low));
  if (now == was) return;
  if (now) {
    congested_.insert(c);
    return;
  }
  congested_.erase(c);
  if (congested_.empty()) resumeAll();
}

void DBServer::Impl::resumeAll() {
  auto resume = std::move(paused_);
  paused_.clear();
  for (auto& w : resume)
    if (auto p = w.lock()) p->resumeReading();
}

void DBServer::Impl::closed(Connection* c, ClientId id) {
  if (congested_.erase(c) && congested_.empty()) resumeAll();
  if (id) {
    serving_.erase(id);
    core_.disconnect(id);
  }
  // Defer the release: the caller is a member function of *c.
  auto it = connections_.find(c);
  if (it != connections_.end()) {
    asio::post(io_, [keep = std::move(it->second)] {});
    connections_.erase(it);
  }
}

void DBServer::Impl::shutdown() {
  if (stopping_) return;
  stopping_ = true;
  boost::system::error_code ec;
  acceptor_.close(ec);
  sweep_.cancel();
  status_.cancel();
  signals_.cancel();
  std::vector<std::shared_ptr<Connection>> all;
  for (auto& [p, c] : connections_) all.push_back(c);
  for (auto& c : all) c->close("server shutting down");
  io_.stop();
}

// Polls without sleeping for busy_poll_seconds after each burst of work, so a reply that
// comes back within that window finds the loop awake instead of paying a wake-up.
void DBServer::Impl::runBusyPolling() {
  const auto window = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.busy_poll_seconds));
  auto last_work = Clock::now();
  while (!io_.stopped()) {
    if (io_.poll() > 0) {
      last_work = Clock::now();
    } else if (Clock::now() - last_work > window) {
      io_.run_one();
      last_work = Clock::now();
    }
  }
}

void DBServer::Impl::run() {
  signals_.async_wait([this](const boost::system::error_code& ec, int signo) {
    if (ec) return;
    log("caught signal " + std::to_string(signo) + ", shutting down");
    shutdown();
  });
  accept();
  scheduleSweep();
  scheduleStatus();
  // A handler that throws (out of memory for a huge packet, say) must not take the DB down:
  // Asio can resume the loop. The connection involved has no pending read any more, so the
  // sweep times it out.
  for (;;) {
    try {
      if (options_.busy_poll_seconds > 0)
        runBusyPolling();
      else
        io_.run();
      return;
    } catch (const std::exception& e) {
      log(std::string("internal error in a handler: ") + e.what() + "; continuing");
    }
  }
}

DBServer::DBServer(DBServerOptions options, std::function<void(const std::string&)> log)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(log))) {}
DBServer::~DBServer() = default;
int DBServer::listen(std::string& error) { return impl_->listen(error); }
void DBServer::run() { impl_->run(); }
void DBServer::stop() { impl_->stop(); }

}  // namespace moos::db
