// nsplug: expands a mission-file template (see docs/nsplug.md).
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "NsplugTool.h"

namespace {

// The original answers its questions with a single key press, no Enter needed. Ctrl-C is
// read as a key (ISIG off) so that declining that way also gives exit status 1.
int readKey() {
  if (!isatty(STDIN_FILENO)) return std::getchar();
  termios saved{};
  if (tcgetattr(STDIN_FILENO, &saved) != 0) return std::getchar();
  termios raw = saved;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);
  raw.c_cc[VMIN] = 1;
  raw.c_cc[VTIME] = 0;
  tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  unsigned char c = 0;
  ssize_t n = read(STDIN_FILENO, &c, 1);
  tcsetattr(STDIN_FILENO, TCSANOW, &saved);
  return n == 1 ? c : -1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return runNsplug(args, {std::cout, readKey, isatty(STDOUT_FILENO) == 1});
}
