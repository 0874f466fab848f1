// MOOSDB: the community's publish/subscribe server. Configuration comes from the mission
// file's globals, then the command line (which wins), as in the original.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "AntlerConfig.h"
#include "ByteSize.h"
#include "DBServer.h"
#include "LockStepSettings.h"
#include "MBUtils.h"
#include "MOOSTime.h"
#include "MissionFile.h"

namespace {

const char* kHelp = R"(Usage: MOOSDB [mission.moos [run_name]] [options]

Runs the MOOSDB of one community. Settings are read from the mission file's globals
(default file Mission.moos; a missing file is noted and defaults are used) and overridden
by the command line.

Mission file globals:
  ServerPort = <port>         listening port (default 9000)
  Community = <name>          community name (default #1)
  MOOSTimeWarp = <factor>     time warp (default 1)
  ClientTimeout = <seconds>   drop clients silent this long (default 5)
  LockStep = true             the DB is the clock: every app ticks in simulated time
                              (docs/lockstep.md; also LockStepStart, LockStepSeed,
                              LockStepWaitFor, LockStepStartTimeout)

Options:
  --moos_port=<port>          listening port; 0 picks a free one (printed when listening)
  --moos_community=<name>     community name
  --moos_time_warp=<factor>   time warp factor (> 0)
  --moos_timeout=<seconds>    silent-client time-out (real seconds); also the time a new
                              connection has to send its banner and handshake
  --response=[pattern:]ms,... ask matching clients to pace their packets (TIMING dval2)
  --max_client_queue=<bytes>  bytes one client may have queued and unsent before it is cut
                              off (default 32M; suffixes K, M, G)
  --max_message_size=<bytes>  largest packet accepted from a client (default 64M)
  --listen_host=<address>     address to listen on (default 0.0.0.0)
  --busy_poll_us=<us>         after handling traffic, keep polling this long before sleeping
                              (default 0): lower latency at the cost of CPU while busy
  -h, --help                  this text
  -v, --version               version
Accepted and ignored (original options with no effect here): --moos_suicide_disable,
  --moos_no_colour, --moos_quiet, -s/--single_threaded, and the run name pAntler passes
  second. Other unknown arguments are reported and ignored.
)";

bool optionValue(const std::string& arg, const std::string& name, std::string& value) {
  if (!strBegins(arg, name + "=")) return false;
  value = arg.substr(name.size() + 1);
  return true;
}

int fail(const std::string& why) {
  std::cerr << "MOOSDB: " << why << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mission_path = "Mission.moos";
  moos::db::DBServerOptions options;
  double warp = 1.0;
  std::string port_arg, community_arg, warp_arg, timeout_arg, response_arg, queue_arg, message_arg,
      host_arg, busy_arg;
  bool mission_given = false;
  bool run_name_given = false;

  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string v;
    if (arg == "-h" || arg == "--help") {
      std::cout << kHelp;
      return 0;
    } else if (arg == "-v" || arg == "--version") {
      std::cout << "MOOSDB (moosivp) " << MOOSIVP_VERSION << ", MOOS V10 wire protocol\n";
      return 0;
    } else if (optionValue(arg, "--moos_port", port_arg) ||
               optionValue(arg, "--moos_community", community_arg) ||
               optionValue(arg, "--moos_time_warp", warp_arg) ||
               optionValue(arg, "--moos_timeout", timeout_arg) ||
               optionValue(arg, "--response", response_arg) ||
               optionValue(arg, "--max_client_queue", queue_arg) ||
               optionValue(arg, "--max_message_size", message_arg) ||
               optionValue(arg, "--listen_host", host_arg) ||
               optionValue(arg, "--busy_poll_us", busy_arg)) {
      continue;
    } else if (arg == "--moos_suicide_disable" || arg == "--moos_no_colour" ||
               arg == "--moos_quiet" || arg == "-s" || arg == "--single_threaded") {
      continue;
    } else if (!strBegins(arg, "-") && !mission_given) {
      mission_path = arg;
      mission_given = true;
    } else if (!strBegins(arg, "-") && !run_name_given) {
      // The run name pAntler passes second (`MOOSDB mission.moos MOOSDB`); the DB's name
      // comes from its community, so it is accepted and not used.
      run_name_given = true;
    } else {
      std::cerr << "MOOSDB: ignoring unknown argument \"" << arg << "\" (see --help)\n";
    }
  }

  std::string error;
  if (auto mission = MissionFile::load(mission_path, error)) {
    if (auto p = mission->globalDouble("ServerPort")) options.port = static_cast<int>(*p);
    if (auto c = mission->global("Community")) options.core.community = *c;
    if (auto w = mission->globalDouble("MOOSTimeWarp")) warp = *w;
    if (auto t = mission->globalDouble("ClientTimeout")) options.client_timeout = *t;
    std::vector<std::string> problems;
    options.core.lockstep = LockStepSettings::fromMission(*mission, &problems);
    for (const std::string& p : problems) std::cerr << "MOOSDB: " << p << "\n";
    if (options.core.lockstep) {
      // The clock starts once the apps pAntler launches have joined (or said they will not).
      if (auto antler = AntlerConfig::fromMission(*mission))
        for (const AntlerLaunch& l : antler->launches)
          if (!l.run.inhibit_moos_params && l.run.moos_name != "MOOSDB")
            options.core.lockstep->wait_for.push_back(l.run.moos_name);
    }
  } else {
    std::cout << "MOOSDB: note: no mission file \"" << mission_path << "\" (" << error
              << "), running with defaults\n";
  }

  int port = options.port;
  if (!port_arg.empty() && (!setIntOnString(port, port_arg) || port < 0 || port > 65535))
    return fail("bad --moos_port value \"" + port_arg + "\"");
  options.port = port;
  if (!community_arg.empty()) options.core.community = community_arg;
  if (!warp_arg.empty() && !setPosDoubleOnString(warp, warp_arg))
    return fail("bad --moos_time_warp value \"" + warp_arg + "\"");
  if (warp <= 0) return fail("MOOSTimeWarp must be > 0");
  if (!timeout_arg.empty() && !setPosDoubleOnString(options.client_timeout, timeout_arg))
    return fail("bad --moos_timeout value \"" + timeout_arg + "\"");
  // A connection that never completes its handshake is as silent as a client that stops
  // talking, so one limit serves both (the original fixes the handshake's at 5 s).
  options.handshake_timeout = options.client_timeout;
  if (!response_arg.empty() && !options.core.response.parse(response_arg, error))
    return fail(error);
  if (!queue_arg.empty()) {
    auto n = moos::db::parseByteSize(queue_arg);
    if (!n || *n == 0) return fail("bad --max_client_queue value \"" + queue_arg + "\"");
    options.core.max_client_queue = *n;
  }
  if (!message_arg.empty()) {
    auto n = moos::db::parseByteSize(message_arg);
    if (!n || *n < 64 || *n > 0x7fffff00u)
      return fail("bad --max_message_size value \"" + message_arg + "\" (64 B to 2 GiB)");
    options.max_message_size = *n;
  }
  if (!host_arg.empty()) options.host = host_arg;
  if (!busy_arg.empty()) {
    double us = 0;
    if (!setNonNegDoubleOnString(us, busy_arg) || us > 1e6)
      return fail("bad --busy_poll_us value \"" + busy_arg + "\" (0 to 1000000)");
    options.busy_poll_seconds = us / 1e6;
  }

  // A lock-step DB keeps its own clock; the warp some tools read stays in the file.
  if (options.core.lockstep) warp = 1;
  SetMOOSTimeWarp(warp);
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) == 0 && host[0]) options.core.hostname = host;

  auto log = [](const std::string& line) { std::cout << "MOOSDB: " << line << std::endl; };
  moos::db::DBServer server(options, log);
  const int bound = server.listen(error);
  if (!bound) return fail(error);
  std::cout << "MOOSDB listening on port " << bound << " (community " << options.core.community;
  if (options.core.lockstep)
    std::cout << ", lock-step";
  else
    std::cout << ", time warp " << warp;
  std::cout << ")" << std::endl;
  server.run();
  return 0;
}
