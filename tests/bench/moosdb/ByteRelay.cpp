#include "ByteRelay.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <stdexcept>
#include <vector>

namespace {

// Up to one 1 MiB message per receive, as a DB reading such a message does.
constexpr size_t kChunk = 1u << 20;

bool sendAll(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// The relay process: forwards between the first two connections until either closes.
[[noreturn]] void relay(int listener, std::vector<char>& buf) {
  int side[2] = {-1, -1};
  for (int& fd : side) {
    fd = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) ::_exit(1);
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  for (;;) {
    pollfd p[2] = {{side[0], POLLIN, 0}, {side[1], POLLIN, 0}};
    if (::poll(p, 2, -1) < 0) {
      if (errno == EINTR) continue;
      ::_exit(1);
    }
    for (int i = 0; i < 2; ++i) {
      if (!p[i].revents) continue;
      const ssize_t n = ::recv(side[i], buf.data(), buf.size(), 0);
      if (n <= 0 || !sendAll(side[1 - i], buf.data(), static_cast<size_t>(n))) ::_exit(0);
    }
  }
}

}  // namespace

ByteRelay::ByteRelay() {
  const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (listener < 0 || ::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listener, 4) != 0 ||
      ::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
    throw std::runtime_error("byte relay: cannot listen on loopback");
  port_ = ntohs(addr.sin_port);
  // Allocated before the fork: the child of a threaded process must not allocate.
  std::vector<char> buf(kChunk);
  child_ = ::fork();
  if (child_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the benchmark
    relay(listener, buf);
  }
  ::close(listener);
  if (child_ < 0) throw std::runtime_error("byte relay: cannot fork");
}

ByteRelay::~ByteRelay() {
  ::kill(child_, SIGKILL);
  ::waitpid(child_, nullptr, 0);
}
