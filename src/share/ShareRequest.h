// What a pShare configuration line, command-line list or PSHARE_CMD asks for, parsed from
// the forms users write (essentials.md §5.2-5.4, §5.7):
//
//   Output = src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=192.168.1.5:9200
//   Output = X->Y:localhost:9832 & multicast_8@2         (short form)
//   Input  = route = localhost:9201, white_list = DEPLOY & MOOS_MANUAL_OVERRIDE
//   PSHARE_CMD = cmd=output, src_name=A, route=localhost:9201
//
// White space is removed everywhere first. A line is all or nothing: on an error nothing
// of it is applied, and the error text is the original's where it has one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ShareRoute.h"

// One output: a variable (or a VARPAT[:APPPAT] pattern) shared on one route.
struct ShareSpec {
  std::string src_name;
  std::string dest_name;  // empty: arrives under its own name
  ShareRoute route;
  double frequency = 0;            // at most this many sends per second on the route; 0 = every one
  std::optional<double> duration;  // seconds active after being (re)stated
  std::optional<unsigned long> max_shares;  // sends in all
};

// One input: a route pShare listens on, with the names it lets in (empty = all).
struct InputSpec {
  ShareRoute route;
  std::vector<std::string> white_list;  // `*`/`?` patterns
};

struct ShareRequest {
  std::vector<ShareSpec> outputs;
  std::vector<InputSpec> inputs;
  std::string error;                  // when set, outputs and inputs are empty
  std::vector<std::string> warnings;  // unknown keys: noted, not fatal
  bool ok() const { return error.empty(); }
};

class ShareRequestParser {
 public:
  ShareRequestParser(MulticastSettings multicast, HostResolver resolve)
      : multicast_(std::move(multicast)), resolve_(std::move(resolve)) {}

  // An `Output` value: the long form when it contains "route" or "Route", else the short.
  ShareRequest output(const std::string& line) const;
  // An `Input` value (always the long form).
  ShareRequest input(const std::string& line) const;
  // -o=: comma-separated short-form mappings.
  ShareRequest shortOutputs(const std::string& list) const;
  // -i=: comma-separated route lists (`multicast_7,localhost:9201`).
  ShareRequest shortInputs(const std::string& list) const;
  // A PSHARE_CMD value: the long form plus cmd=output or cmd=input.
  ShareRequest command(const std::string& text) const;

 private:
  ShareRequest longOutput(const std::string& text) const;
  ShareRequest shortOutput(const std::string& text) const;
  bool routes(const std::string& list, std::vector<ShareRoute>& out, std::string& error) const;

  MulticastSettings multicast_;
  HostResolver resolve_;
};
