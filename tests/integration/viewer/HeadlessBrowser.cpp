#include "HeadlessBrowser.h"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/json.hpp>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <thread>

#include "TestProcess.h"

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace json = boost::json;
using tcp = asio::ip::tcp;

namespace moos::test {

namespace {

std::string base64Decode(const std::string& in) {
  static const std::string chars =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int val = 0, bits = -8;
  for (char c : in) {
    const size_t p = chars.find(c);
    if (p == std::string::npos) continue;
    val = (val << 6) + static_cast<int>(p);
    bits += 6;
    if (bits >= 0) {
      out += static_cast<char>((val >> bits) & 0xff);
      bits -= 8;
    }
  }
  return out;
}

}  // namespace

std::string httpGet(int port, const std::string& target) {
  asio::io_context io;
  tcp::socket socket(io);
  socket.connect(
      tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, "127.0.0.1");
  http::write(socket, req);
  beast::flat_buffer buf;
  http::response<http::string_body> res;
  http::read(socket, buf, res);
  return res.body();
}

struct HeadlessBrowser::Session {
  asio::io_context io;
  beast::websocket::stream<tcp::socket> ws{io};
  int next_id = 0;
  std::vector<std::string> errors;
  bool loaded = false;

  void connect(int port, const std::string& path) {
    ws.next_layer().connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    ws.handshake("127.0.0.1:" + std::to_string(port), path);
    ws.read_message_max(64u << 20);
  }
  // One read is always pending; what it reads waits in `inbox` (Beast may read several
  // frames in one go, so polling the socket would miss some).
  std::deque<std::string> inbox;
  beast::flat_buffer rd;
  bool reading = false;
  void startRead() {
    reading = true;
    ws.async_read(rd, [this](beast::error_code ec, size_t) {
      reading = false;
      if (ec) return;
      inbox.push_back(beast::buffers_to_string(rd.data()));
      rd.consume(rd.size());
      startRead();
    });
  }
  // Reads one message with a deadline; false on time-out.
  bool readOne(json::value& out, double timeout_s) {
    if (!reading && inbox.empty()) startRead();
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (inbox.empty()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= end || !reading) return false;
      io.restart();
      io.run_one_for(std::chrono::duration_cast<std::chrono::milliseconds>(end - now) +
                     std::chrono::milliseconds(1));
    }
    out = json::parse(inbox.front());
    inbox.pop_front();
    return true;
  }
  void noteEvent(const json::object& m) {
    const std::string method = m.contains("method") ? std::string(m.at("method").as_string()) : "";
    if (method == "Page.loadEventFired") loaded = true;
    if (method == "Runtime.exceptionThrown")
      errors.push_back("exception: " + json::serialize(m.at("params")));
    if (method == "Runtime.consoleAPICalled" &&
        m.at("params").as_object().at("type").as_string() == "error")
      errors.push_back("console.error: " + json::serialize(m.at("params").as_object().at("args")));
    if (method == "Log.entryAdded" &&
        m.at("params").as_object().at("entry").as_object().at("level").as_string() == "error")
      errors.push_back("log: " + json::serialize(m.at("params").as_object().at("entry")));
  }
  // Drains events for up to `timeout_s`.
  void pump(double timeout_s) {
    json::value v;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      const double left =
          std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      if (!readOne(v, std::max(0.001, left))) break;
      if (v.is_object()) noteEvent(v.as_object());
    }
  }
  json::value call(const std::string& method, json::object params, double timeout_s = 10) {
    const int id = ++next_id;
    json::object msg{{"id", id}, {"method", method}, {"params", std::move(params)}};
    ws.text(true);
    ws.write(asio::buffer(json::serialize(msg)));
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    json::value v;
    while (true) {
      const double left =
          std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0 || !readOne(v, left))
        throw std::runtime_error("DevTools: no answer to " + method);
      if (!v.is_object()) continue;
      const json::object& o = v.as_object();
      if (o.contains("id") && o.at("id").to_number<int>() == id) {
        if (o.contains("error"))
          throw std::runtime_error(method + ": " + json::serialize(o.at("error")));
        return o.at("result");
      }
      noteEvent(o);
    }
  }
};

bool HeadlessBrowser::available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    if (std::filesystem::exists(std::filesystem::path(p.substr(start, end - start)) / "chromium"))
      return true;
    start = end + 1;
  }
  return false;
}

HeadlessBrowser::HeadlessBrowser(int width, int height) {
  char tmpl[] = "/tmp/moosivp_chromium_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot make a profile folder");
  profile_dir_ = tmpl;
  process_ = std::make_unique<TestProcess>(
      "/usr/bin/chromium",
      std::vector<std::string>{
          "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
          "--disable-background-networking", "--disable-component-update", "--disable-sync",
          "--user-data-dir=" + profile_dir_, "--remote-debugging-port=0",
          "--window-size=" + std::to_string(width) + "," + std::to_string(height), "about:blank"});
  if (!process_->waitForOutput("DevTools listening on ws://", 30, true))
    throw std::runtime_error("chromium did not start: " + process_->errorOutput());
  std::smatch m;
  const std::string err = process_->errorOutput();
  if (!std::regex_search(err, m, std::regex(R"(ws://127\.0\.0\.1:(\d+)/)")))
    throw std::runtime_error("no DevTools port in: " + err);
  const int port = std::stoi(m[1]);
  // The page target's own WebSocket. A just-started browser may not answer on its first
  // page target yet (it is still committing about:blank), so attaching is retried.
  for (int attempt = 0; attempt < 10 && !session_; ++attempt) {
    std::string ws_path;
    json::value list = json::parse(httpGet(port, "/json/list"));
    for (const json::value& t : list.as_array())
      if (t.as_object().at("type").as_string() == "page") {
        std::string url(t.as_object().at("webSocketDebuggerUrl").as_string());
        ws_path = url.substr(url.find('/', 5));
        break;
      }
    if (!ws_path.empty()) {
      auto s = std::make_unique<Session>();
      try {
        s->connect(port, ws_path);
        s->call("Runtime.enable", {}, 3);
        session_ = std::move(s);
        break;
      } catch (const std::exception&) {
        // Try the target list again.
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (!session_) throw std::runtime_error("chromium's page target does not answer");
  session_->call("Log.enable", {});
  session_->call("Page.enable", {});
}

HeadlessBrowser::~HeadlessBrowser() {
  session_.reset();
  process_.reset();  // stops chromium's process group
  std::error_code ec;
  std::filesystem::remove_all(profile_dir_, ec);
}

void HeadlessBrowser::navigate(const std::string& url, double timeout_s) {
  session_->loaded = false;
  session_->call("Page.navigate", {{"url", url}});
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!session_->loaded && std::chrono::steady_clock::now() < end) session_->pump(0.2);
  if (!session_->loaded) throw std::runtime_error("page did not load: " + url);
}

std::string HeadlessBrowser::evaluate(const std::string& expression, double timeout_s) {
  json::value r = session_->call("Runtime.evaluate",
                                 {{"expression", expression}, {"returnByValue", true}}, timeout_s);
  const json::object& o = r.as_object();
  if (o.contains("exceptionDetails"))
    throw std::runtime_error("JS exception in " + expression + ": " +
                             json::serialize(o.at("exceptionDetails")));
  const json::object& result = o.at("result").as_object();
  if (!result.contains("value")) return "null";
  return json::serialize(result.at("value"));
}

double HeadlessBrowser::evaluateNumber(const std::string& expression) {
  return json::parse(evaluate(expression)).to_number<double>();
}

bool HeadlessBrowser::waitUntil(const std::string& expression, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    try {
      if (evaluate("!!(" + expression + ")") == "true") return true;
    } catch (const std::runtime_error&) {
      // Not there yet (e.g. pmv undefined while the page loads).
    }
    session_->pump(0.1);
  }
  return false;
}

void HeadlessBrowser::click(double x, double y, const std::string& button) {
  for (const char* type : {"mouseMoved", "mousePressed", "mouseReleased"}) {
    json::object p{{"type", type}, {"x", x}, {"y", y}};
    if (std::string(type) != "mouseMoved") {
      p["button"] = button;
      p["clickCount"] = 1;
    }
    session_->call("Input.dispatchMouseEvent", std::move(p));
  }
}

std::vector<std::string> HeadlessBrowser::consoleErrors() {
  session_->pump(0.05);
  return session_->errors;
}

std::string HeadlessBrowser::screenshot() {
  json::value r = session_->call("Page.captureScreenshot", {{"format", "png"}});
  return base64Decode(std::string(r.as_object().at("data").as_string()));
}

}  // namespace moos::test
