// pShareHub: the TCP hub LCM's tcpq provider connects to, for running pShare where multicast
// is not available (docs/pshare.md, "Without multicast"). Runs until SIGINT or SIGTERM.
//
//   pShareHub [--address=127.0.0.1] [--port=7700]     (--port=0: the kernel picks one)
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "TcpqHub.h"

namespace {

void usage(std::ostream& out) {
  out << "Usage: pShareHub [--address=IP] [--port=N]\n\n"
      << "The hub of LCM's tcpq provider: pShare run with transport=tcpq://IP:PORT sends and\n"
      << "receives through it instead of UDP multicast.\n\n"
      << "  --address=IP   numeric IPv4 address to listen on (default 127.0.0.1)\n"
      << "  --port=N       TCP port (default 7700; 0 lets the kernel choose)\n"
      << "  --help, -h     this text\n"
      << "Prints \"pShareHub listening on IP:PORT\" once it accepts connections.\n";
}

}  // namespace

int main(int argc, char* argv[]) {
  std::string address = "127.0.0.1";
  long port = 7700;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(std::cout), 0;
    if (a.rfind("--address=", 0) == 0) {
      address = a.substr(10);
    } else if (a.rfind("--port=", 0) == 0) {
      char* end = nullptr;
      port = std::strtol(a.c_str() + 7, &end, 10);
      if (*end || port < 0 || port > 65535) {
        std::cerr << "pShareHub: bad port " << a.substr(7) << "\n";
        return 1;
      }
    } else {
      std::cerr << "pShareHub: unknown argument " << a << "\n\n";
      usage(std::cerr);
      return 1;
    }
  }
  // Signals go to one waiting thread, which stops the hub.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  try {
    TcpqHub hub(address, static_cast<uint16_t>(port));
    std::cout << "pShareHub listening on " << address << ":" << hub.port() << std::endl;
    std::thread waiter([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      hub.stop();
    });
    hub.wait();
    const TcpqHubStats s = hub.stats();
    std::cout << "pShareHub stopped: published=" << s.published << " forwarded=" << s.forwarded
              << " dropped=" << s.dropped << std::endl;
    waiter.detach();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
