#include "TcpqHub.h"

#include <atomic>
#include <boost/asio.hpp>
#include <deque>
#include <mutex>
#include <regex>
#include <set>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <vector>

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

constexpr uint32_t kClientMagic = 0x287617fb;
constexpr uint32_t kServerMagic = 0x287617fa;
constexpr uint32_t kVersion = 0x0100;
constexpr uint32_t kPublish = 1;
constexpr uint32_t kSubscribe = 2;
constexpr uint32_t kUnsubscribe = 3;
constexpr uint32_t kMaxField = 64u << 20;       // a channel or payload larger is refused
constexpr size_t kMaxQueuedBytes = 256u << 20;  // per client, before publishes are dropped

uint32_t be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

void putBe32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}

}  // namespace

struct TcpqHub::Impl {
  struct Session : std::enable_shared_from_this<Session> {
    Session(Impl& hub, tcp::socket socket) : hub(hub), socket(std::move(socket)) {}

    void start() {
      readExact(8, [self = shared_from_this()] { self->onHello(); });
    }

    template <class Next>
    void readExact(size_t n, Next next) {
      in.resize(n);
      asio::async_read(socket, asio::buffer(in),
                       [self = shared_from_this(), next](boost::system::error_code ec, size_t) {
                         if (ec) return self->close();
                         next();
                       });
    }

    void onHello() {
      const auto* p = reinterpret_cast<const unsigned char*>(in.data());
      if (be32(p) != kClientMagic) return close();
      std::string reply;
      putBe32(reply, kServerMagic);
      putBe32(reply, kVersion);
      send(std::make_shared<const std::string>(std::move(reply)));
      readRecord();
    }

    void readRecord() {
      readExact(8, [self = shared_from_this()] {
        const auto* p = reinterpret_cast<const unsigned char*>(self->in.data());
        self->type = be32(p);
        const uint32_t len = be32(p + 4);
        if (len > kMaxField) return self->close();
        self->readExact(len, [self] { self->onFirstField(); });
      });
    }

    void onFirstField() {
      if (type == kPublish) {
        channel = in;
        readExact(4, [self = shared_from_this()] {
          const uint32_t len = be32(reinterpret_cast<const unsigned char*>(self->in.data()));
          if (len > kMaxField) return self->close();
          self->readExact(len, [self] {
            self->hub.forward(self->channel, self->in);
            self->readRecord();
          });
        });
        return;
      }
      if (type == kSubscribe || type == kUnsubscribe) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (type == kSubscribe) {
            try {
              subs.push_back({in, std::regex(in)});
            } catch (const std::regex_error&) {
              // A pattern std::regex cannot read matches nothing here.
            }
          } else {
            std::erase_if(subs, [&](const Sub& s) { return s.text == in; });
          }
          matches.clear();
        }
        return readRecord();
      }
      close();
    }

    // True if a subscription matches `ch` (cached per channel: fleets repeat channels).
    bool wants(const std::string& ch) {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = matches.find(ch);
      if (it != matches.end()) return it->second;
      bool yes = false;
      for (const Sub& s : subs) yes = yes || std::regex_match(ch, s.re);
      matches.emplace(ch, yes);
      return yes;
    }

    void send(std::shared_ptr<const std::string> bytes) {
      if (queued_bytes + bytes->size() > kMaxQueuedBytes) {
        ++hub.dropped;
        return;
      }
      queued_bytes += bytes->size();
      out.push_back(std::move(bytes));
      if (out.size() == 1) writeNext();
    }

    void writeNext() {
      asio::async_write(socket, asio::buffer(*out.front()),
                        [self = shared_from_this()](boost::system::error_code ec, size_t) {
                          if (ec) return self->close();
                          self->queued_bytes -= self->out.front()->size();
                          self->out.pop_front();
                          if (!self->out.empty()) self->writeNext();
                        });
    }

    void close() {
      boost::system::error_code ignored;
      socket.close(ignored);
      if (hub.sessions.erase(shared_from_this())) --hub.clients;
    }

    struct Sub {
      std::string text;
      std::regex re;
    };
    Impl& hub;
    tcp::socket socket;
    std::string in;
    std::string channel;
    uint32_t type = 0;
    std::mutex mutex;
    std::vector<Sub> subs;
    std::unordered_map<std::string, bool> matches;
    std::deque<std::shared_ptr<const std::string>> out;
    size_t queued_bytes = 0;
  };

  Impl(const std::string& address, uint16_t port) : acceptor(io) {
    tcp::endpoint at(asio::ip::make_address(address), port);
    acceptor.open(at.protocol());
    acceptor.set_option(tcp::acceptor::reuse_address(true));
    acceptor.bind(at);
    acceptor.listen();
    accept();
    thread = std::thread([this] { io.run(); });
  }

  void accept() {
    acceptor.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
      if (ec) return;
      socket.set_option(tcp::no_delay(true));
      auto s = std::make_shared<Session>(*this, std::move(socket));
      sessions.insert(s);
      ++clients;
      s->start();
      accept();
    });
  }

  // On the hub's thread: one record, shared by every client that wants it.
  void forward(const std::string& channel, const std::string& data) {
    ++published;
    std::shared_ptr<const std::string> record;
    for (const auto& s : sessions) {
      if (!s->wants(channel)) continue;
      if (!record) {
        std::string r;
        r.reserve(12 + channel.size() + data.size());
        putBe32(r, kPublish);
        putBe32(r, static_cast<uint32_t>(channel.size()));
        r += channel;
        putBe32(r, static_cast<uint32_t>(data.size()));
        r += data;
        record = std::make_shared<const std::string>(std::move(r));
      }
      ++forwarded;
      s->send(record);
    }
  }

  asio::io_context io;
  tcp::acceptor acceptor;
  std::set<std::shared_ptr<Session>> sessions;  // touched on the hub's thread only
  std::atomic<uint64_t> clients{0}, published{0}, forwarded{0}, dropped{0};
  std::thread thread;
};

TcpqHub::TcpqHub(const std::string& address, uint16_t port) {
  try {
    impl_ = std::make_unique<Impl>(address, port);
  } catch (const std::exception& e) {
    throw std::runtime_error("pShareHub: cannot listen on " + address + ":" + std::to_string(port) +
                             ": " + e.what());
  }
}

TcpqHub::~TcpqHub() {
  stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

uint16_t TcpqHub::port() const { return impl_->acceptor.local_endpoint().port(); }

TcpqHubStats TcpqHub::stats() const {
  TcpqHubStats s;
  s.clients = impl_->clients;
  s.published = impl_->published;
  s.forwarded = impl_->forwarded;
  s.dropped = impl_->dropped;
  return s;
}

void TcpqHub::wait() {
  if (impl_->thread.joinable()) impl_->thread.join();
}

void TcpqHub::stop() { impl_->io.stop(); }
