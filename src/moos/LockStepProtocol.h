// What lock-step clients and the MOOSDB say to each other (docs/lockstep.md). Everything
// travels as ordinary NOTIFY messages on reserved variables, so the V10 wire is unchanged;
// the DB takes these out of the stream (they are never stored, forwarded or logged):
//
//   LOCKSTEP_JOIN  client -> DB  double: the client's AppTick period in simulated seconds;
//                                sent first after the welcome, it makes the client a
//                                participant (a client whose first packet has none is passive)
//   LOCKSTEP_TICK  DB -> client  double: the time granted; pushed after all the mail owed
//   LOCKSTEP_DONE  client -> DB  string "period=<s>[,leave][,halt]": the tick is over (sent
//                                after the tick's posts, so TCP order delivers those first)
//
// A lock-step DB says so in its welcome's source_aux: "hostname=<host>,lockstep=true".
#pragma once

#include <string>

namespace lockstep {

inline constexpr const char* kJoinVar = "LOCKSTEP_JOIN";
inline constexpr const char* kTickVar = "LOCKSTEP_TICK";
inline constexpr const char* kDoneVar = "LOCKSTEP_DONE";
inline constexpr const char* kWelcomeToken = "lockstep";

struct Done {
  double period = 0;   // the period the client wants from now on; <= 0: unchanged
  bool leave = false;  // the client quits: it leaves the schedule with this tick
  bool halt = false;   // and the clock stops with it (the mission is over)
};
std::string encodeDone(const Done& done);
Done parseDone(const std::string& value);

// True for the variables above (all start with "LOCKSTEP_").
bool isLockStepVar(const std::string& key);

}  // namespace lockstep
