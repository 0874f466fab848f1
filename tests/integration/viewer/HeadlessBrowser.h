// Headless Chromium driven over the DevTools protocol, for the viewers' browser tests and
// benchmarks (no npm, no driver binary): the test starts Debian's `chromium` with a fresh
// profile and a free debugging port, attaches to its page over a WebSocket, and then
//
//   HeadlessBrowser b;                                   // starts chromium on about:blank
//   b.navigate("http://127.0.0.1:" + port + "/");        // waits for the load event
//   auto v = b.evaluate("pmv.vehicles().alpha.x");        // a JSON value, as text
//   b.click(400, 300);                                    // a real mouse click (left)
//   b.consoleErrors();                                    // errors and exceptions seen
//
// The browser is stopped (its process group) when the object goes. Throws
// std::runtime_error when chromium is missing or does not answer.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace moos::test {

class TestProcess;

class HeadlessBrowser {
 public:
  explicit HeadlessBrowser(int width = 1280, int height = 800);
  ~HeadlessBrowser();
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

  static bool available();  // chromium on PATH

  void navigate(const std::string& url, double timeout_s = 20);
  // The expression's value as JSON text ("null" when undefined); throws on an exception.
  std::string evaluate(const std::string& expression, double timeout_s = 10);
  double evaluateNumber(const std::string& expression);
  // Polls `expression` until it is true (JS truthiness) or the time is up.
  bool waitUntil(const std::string& expression, double timeout_s);
  // Mouse press and release at page coordinates (CSS pixels); button "left" or "right".
  void click(double x, double y, const std::string& button = "left");
  // Console errors, uncaught exceptions and error log entries, as text.
  std::vector<std::string> consoleErrors();
  // A PNG of the page.
  std::string screenshot();

 private:
  struct Session;
  std::unique_ptr<TestProcess> process_;
  std::unique_ptr<Session> session_;
  std::string profile_dir_;
};

// The body of GET `target` from 127.0.0.1:`port` (the viewers' /state.json and
// /snapshot.png, and Chromium's /json/list); throws when nothing answers there.
std::string httpGet(int port, const std::string& target);

}  // namespace moos::test
