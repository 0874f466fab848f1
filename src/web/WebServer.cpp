#include "WebServer.h"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <thread>

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hexValue(s[i + 1]) >= 0 &&
               hexValue(s[i + 2]) >= 0) {
      out += static_cast<char>(hexValue(s[i + 1]) * 16 + hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> parseQuery(const std::string& query) {
  std::map<std::string, std::string> out;
  size_t start = 0;
  while (start <= query.size()) {
    size_t end = query.find('&', start);
    if (end == std::string::npos) end = query.size();
    const std::string part = query.substr(start, end - start);
    if (!part.empty()) {
      const size_t eq = part.find('=');
      out[unescape(part.substr(0, eq))] =
          eq == std::string::npos ? "" : unescape(part.substr(eq + 1));
    }
    start = end + 1;
  }
  return out;
}

std::optional<double> queryNumber(const HttpRequest& req, const std::string& key) {
  auto it = req.query.find(key);
  if (it == req.query.end() || it->second.empty()) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(it->second.c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(d)) return std::nullopt;
  return d;
}

class WsSession;

struct WebServer::Impl {
  WebServer& owner;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::mutex mutex;  // guards sessions (send() comes from other threads)
  std::map<uint64_t, std::shared_ptr<WsSession>> sessions;
  uint64_t next_id = 0;

  explicit Impl(WebServer& o) : owner(o) {}
  void accept();
};

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(WebServer::Impl& server, tcp::socket socket, uint64_t id)
      : server_(server), ws_(std::move(socket)), id_(id) {}

  void start(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->closed();
      {
        std::lock_guard<std::mutex> lock(self->server_.mutex);
        self->server_.sessions[self->id_] = self;
      }
      ++self->server_.owner.clients_;
      self->open_ = true;
      if (self->server_.owner.open_) self->server_.owner.open_(self->id_);
      self->read();
    });
  }

  // On the server thread.
  void queue(std::string text) {
    if (!open_) return;
    queued_bytes_ += text.size();
    out_.push_back(std::move(text));
    if (out_.size() == 1) write();
  }
  size_t queuedBytes() const { return queued_bytes_.load(); }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) return self->closed();
      const std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      if (self->server_.owner.message_) self->server_.owner.message_(self->id_, text);
      self->read();
    });
  }
  void write() {
    ws_.text(true);
    ws_.async_write(asio::buffer(out_.front()),
                    [self = shared_from_this()](beast::error_code ec, size_t n) {
                      if (ec) return self->closed();
                      self->server_.owner.bytes_sent_ += n;
                      self->queued_bytes_ -= self->out_.front().size();
                      self->out_.pop_front();
                      if (!self->out_.empty()) self->write();
                    });
  }
  void closed() {
    if (!open_) return;
    open_ = false;
    out_.clear();
    queued_bytes_ = 0;
    {
      std::lock_guard<std::mutex> lock(server_.mutex);
      server_.sessions.erase(id_);
    }
    --server_.owner.clients_;
    if (server_.owner.close_) server_.owner.close_(id_);
  }

  WebServer::Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  uint64_t id_;
  beast::flat_buffer in_;
  std::deque<std::string> out_;
  std::atomic<size_t> queued_bytes_{0};
  bool open_ = false;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(WebServer::Impl& server, tcp::socket socket)
      : server_(server), stream_(std::move(socket)) {}
  void start() { read(); }

 private:
  void read() {
    req_ = {};
    stream_.expires_after(std::chrono::seconds(60));
    http::async_read(stream_, buffer_, req_,
                     [self = shared_from_this()](beast::error_code ec, size_t) {
                       if (ec) return self->shutdown();
                       self->handle();
                     });
  }
  void handle() {
    const std::string target(req_.target());
    const size_t q = target.find('?');
    const std::string path = target.substr(0, q);
    if (websocket::is_upgrade(req_) && path == server_.owner.options_.ws_path) {
      stream_.expires_never();
      std::make_shared<WsSession>(server_, stream_.release_socket(), ++server_.next_id)
          ->start(std::move(req_));
      return;
    }
    HttpRequest r;
    r.method = std::string(req_.method_string());
    r.target = target;
    r.path = path;
    if (q != std::string::npos) r.query = parseQuery(target.substr(q + 1));
    r.body = req_.body();
    HttpResponse out;
    if (server_.owner.http_) {
      try {
        out = server_.owner.http_(r);
      } catch (const std::exception& e) {
        out = {500, "text/plain; charset=utf-8", std::string("error: ") + e.what(), {}};
      }
    } else {
      out = {404, "text/plain; charset=utf-8", "not found", {}};
    }
    auto res = std::make_shared<http::response<http::string_body>>(
        static_cast<http::status>(out.status), req_.version());
    res->set(http::field::server, "moosivp");
    res->set(http::field::content_type, out.content_type);
    res->set(http::field::cache_control, "no-store");
    for (const auto& [k, v] : out.headers) res->set(k, v);
    res->keep_alive(req_.keep_alive());
    res->body() = std::move(out.body);
    res->prepare_payload();
    http::async_write(stream_, *res,
                      [self = shared_from_this(), res](beast::error_code ec, size_t) {
                        if (ec || !res->keep_alive()) return self->shutdown();
                        self->read();
                      });
  }
  void shutdown() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  WebServer::Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> req_;
};

void WebServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec == asio::error::operation_aborted) return;
    } else {
      std::make_shared<HttpSession>(*this, std::move(socket))->start();
    }
    accept();
  });
}

WebServer::WebServer(WebServerOptions options) : options_(std::move(options)) {}

WebServer::~WebServer() { stop(); }

bool WebServer::start(std::string* why) {
  if (impl_) return true;
  impl_ = std::make_unique<Impl>(*this);
  try {
    const tcp::endpoint ep(asio::ip::make_address(options_.bind),
                           static_cast<unsigned short>(options_.port));
    impl_->acceptor.open(ep.protocol());
    impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
    impl_->acceptor.bind(ep);
    impl_->acceptor.listen();
    port_ = impl_->acceptor.local_endpoint().port();
  } catch (const std::exception& e) {
    if (why)
      *why = "cannot serve on " + options_.bind + ":" + std::to_string(options_.port) + ": " +
             e.what();
    impl_.reset();
    return false;
  }
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
  return true;
}

void WebServer::stop() {
  if (!impl_) return;
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->sessions.clear();
  }
  impl_.reset();
}

void WebServer::send(uint64_t client, std::string text) {
  if (!impl_) return;
  std::shared_ptr<WsSession> s;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->sessions.find(client);
    if (it == impl_->sessions.end()) return;
    s = it->second;
  }
  asio::post(impl_->io, [s, t = std::move(text)]() mutable { s->queue(std::move(t)); });
}

void WebServer::broadcast(const std::string& text) {
  if (!impl_) return;
  std::vector<std::shared_ptr<WsSession>> all;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    for (auto& [id, s] : impl_->sessions) all.push_back(s);
  }
  for (auto& s : all) asio::post(impl_->io, [s, text] { s->queue(text); });
}

size_t WebServer::queuedBytes(uint64_t client) const {
  if (!impl_) return 0;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->sessions.find(client);
  return it == impl_->sessions.end() ? 0 : it->second->queuedBytes();
}
