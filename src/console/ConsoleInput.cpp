#include "ConsoleInput.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace {

// Saved terminal state, restored at exit and on fatal signals. Global because signal
// handlers can reach nothing else; tcsetattr is async-signal-safe.
termios g_saved;
bool g_raw = false;

void restoreTerminal() {
  if (g_raw) tcsetattr(STDIN_FILENO, TCSANOW, &g_saved);
  g_raw = false;
}

extern "C" void restoreAndReraise(int sig) {
  restoreTerminal();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

ConsoleInput::ConsoleInput() {
  if (!isatty(STDIN_FILENO)) return;
  // A background process (`uXMS &`, or launched by pAntler in its own group) that touched
  // the terminal would be stopped by SIGTTIN/SIGTTOU; it goes without keys instead.
  if (tcgetpgrp(STDIN_FILENO) != getpgrp()) {
    open_ = false;
    return;
  }
  if (tcgetattr(STDIN_FILENO, &g_saved) != 0) return;
  termios raw = g_saved;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  if (tcsetattr(STDIN_FILENO, TCSANOW, &raw) != 0) return;
  g_raw = true;
  std::atexit(restoreTerminal);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, restoreAndReraise);
}

ConsoleInput::~ConsoleInput() { restoreTerminal(); }

std::string ConsoleInput::readAvailable() {
  std::string typed;
  while (open_) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0 || !(p.revents & (POLLIN | POLLHUP))) break;
    char buf[256];
    ssize_t n = read(STDIN_FILENO, buf, sizeof(buf));
    if (n <= 0) {
      open_ = false;  // end of input (or an error): stop asking
      break;
    }
    typed.append(buf, static_cast<size_t>(n));
  }
  return typed;
}
