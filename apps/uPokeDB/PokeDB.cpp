#include "PokeDB.h"

#include <algorithm>
#include <iostream>

#include "MOOSTime.h"
#include "PokeReport.h"

namespace {
constexpr double kAnswerTimeout = 2.0;  // seconds to wait for the DB's ALL answer
constexpr int kMaxAttempts = 5;         // unanswered requests before giving up
constexpr double kWaitNotice = 2.0;     // real seconds unconnected before saying so
}  // namespace

PokeDB::PokeDB(std::vector<PokeRequest> pokes) : pokes_(std::move(pokes)) {
  SetMissionFileRequired(false);
  SetLockStepObserver();    // a tool outside the mission: never holds up its clock
  AllowUndeclaredParams();  // it reads no configuration block (56.1)
  SetAppFreq(20);
  SetAppSynopsis(
      "Pokes the MOOSDB with one or more variable-value pairs, shows their values before and\n"
      "after, and exits.");
  Interface().publishes("USER-DEFINED", "the variables named on the command line");
  Interface().subscribes("USER-DEFINED", "the same variables, for the before/after report");
}

std::vector<std::string> PokeDB::PokedVariables() const {
  std::vector<std::string> vars;
  for (const PokeRequest& p : pokes_)
    if (std::find(vars.begin(), vars.end(), p.var()) == vars.end()) vars.push_back(p.var());
  return vars;
}

bool PokeDB::OnStartUp() {
  started_real_ = MOOSRealTime();
  return true;
}

bool PokeDB::OnConnectToServer() {
  for (const std::string& var : PokedVariables()) Register(var, 0);
  return true;
}

bool PokeDB::Iterate() {
  if (done_) return true;
  if (!IsConnected()) {
    // The client retries quietly; say once what is awaited, so a wrong port is noticed.
    if (!said_waiting_ && MOOSRealTime() - started_real_ > kWaitNotice) {
      std::cerr << GetAppName() << ": waiting for a MOOSDB at " << GetServerHost() << ":"
                << GetServerPort() << " (Ctrl-C to give up)\n";
      said_waiting_ = true;
    }
    return true;
  }
  MOOSMSG_LIST before, after;
  // The pokes and the second request travel in order on one connection, so the DB answers
  // the second request after it has applied the pokes.
  bool ok = ServerRequest("ALL", before, kAnswerTimeout);
  if (ok) {
    for (const PokeRequest& p : pokes_) {
      PokeValue v = p.valueAt(MOOSTime());
      if (v.is_double)
        Notify(p.var(), v.dval);
      else
        Notify(p.var(), v.sval);
    }
    ok = ServerRequest("ALL", after, kAnswerTimeout);
  }
  if (!ok) {
    if (++attempts_ >= kMaxAttempts) {
      std::cerr << GetAppName() << ": the MOOSDB did not answer; giving up\n";
      failed_ = true;
      RequestQuit();
    }
    return true;
  }
  const std::vector<std::string> vars = PokedVariables();
  std::cout << "\n\n"
            << pokeReport(kPriorHeading, vars, before) << "\n\n"
            << pokeReport(kAfterHeading, vars, after) << std::flush;
  done_ = true;
  RequestQuit();
  return true;
}

void PokeDB::PrintHelp(std::ostream& out) const {
  out << "Usage: uPokeDB [file.moos] VAR=value [VAR:=value ...] [OPTIONS]\n\n"
      << "Pokes the MOOSDB with one or more variable-value pairs, shows their values before\n"
      << "and after, and exits.\n\n"
      << "  VAR=value       posts a double if value is numeric, a string otherwise\n"
      << "  VAR:=value      posts value as a string even if it is numeric\n"
      << "  @MOOSTIME       in a value, replaced by the current MOOS time\n\n"
      << "Options:\n"
      << "  --host=<IPAddress>   MOOSDB host (also --serverhost=, --server_host=)\n"
      << "  --port=<PortNumber>  MOOSDB port (also --serverport=, --server_port=)\n"
      << "      Without a mission file or these options, uPokeDB asks for both.\n"
      << "  --help, -h           Display this help message.\n"
      << "  --interface, -i      Display MOOS publications and subscriptions.\n"
      << "  --version, -v        Display the release version.\n\n"
      << "Examples:\n"
      << "  uPokeDB alpha.moos DEPLOY=true, MOOS_MANUAL_OVERRIDE=false\n"
      << "  uPokeDB FOO=bar TEMP=98.6 MOTTO=\"such is life\" TEMP_STRING:=98.6 --port=9000\n"
      << "  uPokeDB file.moos FOOBAR=color:red,timestamp=@MOOSTIME\n";
}
