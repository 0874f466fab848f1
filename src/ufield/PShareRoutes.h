// pShare routes as the brokers write them (essentials.md §5.4, §5.7). A route list is
// '&'-separated HOST:PORT and multicast_N items, the form pShare's `route=` accepts.
#pragma once

#include <string>

// PSHARE_INPUT_SUMMARY ("localhost:9200,224.1.1.11:24468:multicast_8") as a route list
// ("localhost:9200&multicast_8"): the routes other communities send to.
std::string iroutesFromInputSummary(const std::string& summary);

// A peer's advertised input routes as seen from here: a peer listening on "localhost" is
// reached at its own host IP, unless that IP is itself a loopback name (one machine).
std::string routesTowardPeer(const std::string& iroutes, const std::string& peer_hostip);

// The run-time share request: "cmd=output,src_name=SRC,dest_name=DEST,route=ROUTE".
std::string pshareOutputCommand(const std::string& src, const std::string& dest,
                                const std::string& route);

// The port of the first HOST:PORT route in a route list ("" if there is none).
std::string firstRoutePort(const std::string& iroutes);
