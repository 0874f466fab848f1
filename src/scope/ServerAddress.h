// Where the scoping tools find their MOOSDB when no mission file says so (users guide 56.4,
// 53.5): host and port options on the command line, or else a prompt with the conventional
// defaults (localhost, 9000) that the user accepts with the Return key.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

struct ServerAddress {
  std::optional<std::string> host;
  std::optional<int> port;
};

// If `arg` is a host or port option (--host=, --serverhost=, --server_host=, --mooshost=,
// --moos_host=, and the same for port), stores its value in `address` and returns true.
// `bad` is set to a message when the option is known but its value is not usable.
bool takeServerOption(const std::string& arg, ServerAddress& address, std::string& bad);

// Asks for whichever of host and port is still unset, on `out`, reading answers from `in`.
// An empty answer (or end of input) takes the default; a bad port is asked again.
void promptForServer(ServerAddress& address, std::istream& in, std::ostream& out);

// True for a mission file argument: "*.moos" or "*.moos++".
bool isMissionFileName(const std::string& arg);

// The framework's spelling of the address, for an app's argument list.
std::string hostArgument(const std::string& host);
std::string portArgument(int port);
