// uPlayback, headless (essentials.md §7; docs/uplayback.md): an .alog replayed into a live
// MOOSDB under its logged variables and sources, at any speed, from any time, with pause,
// step and seek from the terminal or PLAYBACK_CMD.
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "MOOSAsyncCommClient.h"
#include "MOOSTime.h"
#include "MissionFile.h"
#include "PlaybackCommandLine.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStop(int sig) {
  g_stop = true;
  std::signal(sig, SIG_DFL);
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Single keys from a terminal, whole lines from a pipe.
class Keyboard {
 public:
  Keyboard() : tty_(::isatty(0) != 0) {
    if (!tty_ || ::tcgetattr(0, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    raw_ = ::tcsetattr(0, TCSANOW, &raw) == 0;
  }
  ~Keyboard() {
    if (raw_) ::tcsetattr(0, TCSANOW, &saved_);
  }
  // Waits up to `timeout_s` for input; the commands typed (empty: none).
  std::vector<std::string> read(double timeout_s) {
    std::vector<std::string> out;
    pollfd p{0, POLLIN, 0};
    const int ms = static_cast<int>(std::clamp(timeout_s, 0.0, 0.1) * 1000);
    if (closed_ || ::poll(&p, 1, ms) <= 0) {
      if (closed_ && ms > 0) ::poll(nullptr, 0, ms);
      return out;
    }
    char buf[256];
    const ssize_t n = ::read(0, buf, sizeof buf);
    if (n <= 0) {
      closed_ = true;
      return out;
    }
    if (raw_) {
      for (ssize_t i = 0; i < n; ++i) out.emplace_back(1, buf[i]);
      return out;
    }
    line_.append(buf, static_cast<size_t>(n));
    for (size_t nl; (nl = line_.find('\n')) != std::string::npos;) {
      out.push_back(line_.substr(0, nl));
      line_.erase(0, nl + 1);
    }
    return out;
  }
  bool terminal() const { return tty_; }

 private:
  bool tty_ = false;
  bool raw_ = false;
  bool closed_ = false;
  termios saved_{};
  std::string line_;
};

}  // namespace

int main(int argc, char* argv[]) {
  std::string error;
  auto cl = PlaybackCommandLine::parse(std::vector<std::string>(argv + 1, argv + argc), error);
  if (!cl) return std::cerr << "uPlayback: " << error << "\n", 1;
  if (cl->help) return std::cout << kPlaybackHelp, 0;
  if (cl->version) return std::cout << "uPlayback (moosivp " << MOOSIVP_VERSION << ")\n", 0;
  if (!cl->mission.empty()) {
    if (auto m = MissionFile::load(cl->mission, error)) {
      if (auto h = m->global("ServerHost"); h && !h->empty()) cl->host = *h;
      if (auto p = m->globalDouble("ServerPort"); p && !cl->port_given)
        cl->port = static_cast<int>(*p);
      if (auto w = m->globalDouble("MOOSTimeWarp"); w && *w > 0) SetMOOSTimeWarp(*w);
    } else {
      return std::cerr << "uPlayback: " << error << "\n", 1;
    }
  }

  PlaybackReader reader;
  if (!reader.open(cl->alog, cl->filter))
    return std::cerr << "uPlayback: " << cl->alog << ": " << reader.error() << "\n", 1;

  MOOSAsyncCommClient comms;
  MOOSClientOptions o;
  o.host = cl->host;
  o.port = cl->port;
  o.name = cl->name;
  o.quiet = cl->quiet;
  comms.Register("PLAYBACK_CMD", 0);
  if (!comms.Run(o)) return std::cerr << "uPlayback: cannot start the client\n", 1;
  std::signal(SIGINT, onStop);
  std::signal(SIGTERM, onStop);
  while (!comms.WaitUntilConnected(2.0)) {
    if (g_stop || comms.IsPoisoned()) return 1;
    std::cerr << "uPlayback: waiting for a MOOSDB at " << cl->host << ":" << cl->port << "\n";
  }

  const double log_start = reader.logStart().value_or(0);
  auto post = [&](const PlaybackEntry& e) {
    const double stamp = cl->log_stamps ? log_start + e.time : -1;
    CMOOSMsg m = e.numeric ? CMOOSMsg(MOOS_NOTIFY, e.var, e.number, stamp)
                           : CMOOSMsg(MOOS_NOTIFY, e.var, e.value, stamp);
    if (e.binary) m.MarkAsBinary();
    m.m_sSrc = e.src;  // the original's source faking: as the app that posted it
    m.m_sSrcAux = e.aux;
    comms.PostKeepingSource(m);
  };
  auto post_time = [&](double t) { comms.Notify("PLAYBACK_DB_TIME", t); };
  PlaybackSession session(reader, cl->options, post, post_time, wallNow());

  Keyboard keys;
  const bool status = !cl->quiet && ::isatty(2);
  double last_status = 0;
  const double began = wallNow();
  while (!session.done() && !g_stop) {
    const double due = session.advance(wallNow());
    std::vector<std::string> commands = keys.read(due - wallNow());
    MOOSMSG_LIST mail;
    comms.Fetch(mail);
    for (const CMOOSMsg& m : mail)
      if (m.GetKey() == "PLAYBACK_CMD" && m.IsString()) commands.push_back(m.GetString());
    for (const std::string& text : commands)
      if (auto c = PlaybackCommand::parse(text)) session.command(*c, wallNow());
    if (status && wallNow() - last_status > 0.25) {
      last_status = wallNow();
      std::fprintf(stderr, "\r  log %10.2f  x%-6g  posted %-10llu %s", session.position(),
                   session.speed(), static_cast<unsigned long long>(session.posted()),
                   session.paused() ? "[paused]" : "        ");
    }
  }
  comms.Flush(10);
  if (status) std::fprintf(stderr, "\n");
  if (!cl->quiet)
    std::fprintf(stderr, "uPlayback: %llu entries posted, up to log time %.2f, in %.1f s\n",
                 static_cast<unsigned long long>(session.posted()), session.position(),
                 wallNow() - began);
  comms.Close(true);
  return 0;
}
