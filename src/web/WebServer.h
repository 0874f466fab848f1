// A small HTTP + WebSocket server for the viewers' pages (Boost.Beast, all of it inside
// WebServer.cpp so no other file pays for Beast's headers). One thread runs the server; the
// handlers run on it. HTTP requests go to one handler; a GET on `ws_path` with an upgrade
// becomes a WebSocket whose text messages go to another, and send()/broadcast() may be
// called from any thread. A client that does not keep up has its messages queue; its
// queued byte count tells the caller to hold back (the viewer then sends it one catch-up).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct HttpRequest {
  std::string method;  // "GET", "POST"...
  std::string target;  // "/snapshot.png?w=800&h=600"
  std::string path;    // "/snapshot.png"
  std::map<std::string, std::string> query;
  std::string body;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

struct WebServerOptions {
  std::string bind = "127.0.0.1";
  int port = 9080;  // 0: the kernel picks one (tests)
  std::string ws_path = "/ws";
};

class WebServer {
 public:
  using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;
  using ClientEvent = std::function<void(uint64_t client)>;
  using ClientMessage = std::function<void(uint64_t client, const std::string& text)>;

  explicit WebServer(WebServerOptions options);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Set before start().
  void onHttp(HttpHandler h) { http_ = std::move(h); }
  void onOpen(ClientEvent h) { open_ = std::move(h); }
  void onMessage(ClientMessage h) { message_ = std::move(h); }
  void onClose(ClientEvent h) { close_ = std::move(h); }

  // Binds and starts the server thread; false (with `why`) if the address cannot be bound.
  bool start(std::string* why = nullptr);
  void stop();
  int port() const { return port_; }

  void send(uint64_t client, std::string text);
  void broadcast(const std::string& text);
  size_t clientCount() const { return clients_.load(); }
  // Bytes queued for a client and not yet written (0 for an unknown client).
  size_t queuedBytes(uint64_t client) const;
  // WebSocket payload bytes written so far, over all clients.
  uint64_t bytesSent() const { return bytes_sent_.load(); }

  struct Impl;
  friend class WsSession;
  friend class HttpSession;

 private:
  WebServerOptions options_;
  HttpHandler http_;
  ClientEvent open_, close_;
  ClientMessage message_;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  std::atomic<size_t> clients_{0};
  std::atomic<uint64_t> bytes_sent_{0};
};

// "a=1&b=x%20y" -> {a:1, b:"x y"}.
std::map<std::string, std::string> parseQuery(const std::string& query);
// The query parameter `key` as a finite number, if it is one.
std::optional<double> queryNumber(const HttpRequest& req, const std::string& key);
