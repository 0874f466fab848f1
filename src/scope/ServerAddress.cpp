#include "ServerAddress.h"

#include <istream>
#include <iterator>
#include <ostream>

#include "MBUtils.h"

namespace {

constexpr const char* kDefaultHost = "localhost";
constexpr int kDefaultPort = 9000;

bool optionValue(const std::string& arg, const char* const names[], size_t count,
                 std::string& value) {
  for (size_t i = 0; i < count; ++i) {
    std::string prefix = std::string("--") + names[i] + "=";
    if (strBegins(arg, prefix)) {
      value = arg.substr(prefix.size());
      return true;
    }
  }
  return false;
}

std::optional<int> portNumber(const std::string& text) {
  int port = 0;
  if (!setIntOnString(port, text) || port <= 0 || port > 65535) return std::nullopt;
  return port;
}

}  // namespace

bool takeServerOption(const std::string& arg, ServerAddress& address, std::string& bad) {
  static const char* const hosts[] = {"host", "serverhost", "server_host", "mooshost", "moos_host"};
  static const char* const ports[] = {"port", "serverport", "server_port", "moosport", "moos_port"};
  std::string value;
  if (optionValue(arg, hosts, std::size(hosts), value)) {
    if (stripBlankEnds(value).empty())
      bad = "empty server host in " + arg;
    else
      address.host = stripBlankEnds(value);
    return true;
  }
  if (optionValue(arg, ports, std::size(ports), value)) {
    if (auto port = portNumber(value))
      address.port = *port;
    else
      bad = "bad server port in " + arg + " (expected 1-65535)";
    return true;
  }
  return false;
}

void promptForServer(ServerAddress& address, std::istream& in, std::ostream& out) {
  if (!address.host) {
    out << "Enter Server: [" << kDefaultHost << "] " << std::flush;
    std::string answer;
    if (!std::getline(in, answer)) out << "\n";
    answer = stripBlankEnds(answer);
    address.host = answer.empty() ? kDefaultHost : answer;
    out << "  The server is set to \"" << *address.host << "\"\n";
  }
  if (address.port) return;
  while (!address.port) {
    out << "Enter Port: [" << kDefaultPort << "] " << std::flush;
    std::string answer;
    bool ended = !std::getline(in, answer);
    if (ended) out << "\n";
    answer = stripBlankEnds(answer);
    if (answer.empty()) {
      address.port = kDefaultPort;
    } else if (auto port = portNumber(answer)) {
      address.port = *port;
    } else {
      out << "  \"" << answer << "\" is not a port number (1-65535)\n";
      if (ended) address.port = kDefaultPort;
    }
  }
  out << "  The port is set to \"" << *address.port << "\"\n" << std::flush;
}

bool isMissionFileName(const std::string& arg) {
  return !strBegins(arg, "-") && (strEnds(arg, ".moos") || strEnds(arg, ".moos++"));
}

std::string hostArgument(const std::string& host) { return "--moos_host=" + host; }
std::string portArgument(int port) { return "--moos_port=" + std::to_string(port); }
