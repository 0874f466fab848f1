// pShare's outgoing routing table (essentials.md §5.5): which variables go out on which
// routes under which names, and when a route may send (frequency, duration, max_shares).
//
// Plain shares are kept per variable. Wildcard shares (`VARPAT[:APPPAT]`) become plain
// routes of their own the first time a matching variable arrives; `^` as dest_name with a
// single leading or trailing `*` forwards the part the `*` matched. Restating an identical
// route (same variable, name, route) renews it instead of adding a second one.
#pragma once

#include <list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "MOOSMsg.h"
#include "ShareRequest.h"

struct OutputRoute {
  std::string dest_name;  // the name it arrives under
  ShareRoute route;
  double frequency = 0;
  std::optional<double> duration;
  std::optional<unsigned long> max_shares;
  double stated_at = 0;  // MOOS time it was last (re)stated
  double last_sent = -1;
  unsigned long sent = 0;
  bool one_shot = false;  // restated with duration=0: the re-delivered value goes out once

  // May it send at `now` (duration and max_shares; frequency is checked separately)?
  bool active(double now) const;
  bool dueAt(double now) const;  // active and the frequency allows a send now
};

class OutputTable {
 public:
  // What the app must do with its subscriptions after add().
  struct Effect {
    enum Kind { None, Register, WildcardRegister, Reregister } kind = None;
    std::string var;          // the variable, or the variable pattern
    std::string app_pattern;  // wildcard shares
  };
  // One send: the route and the name the message leaves under.
  struct Forward {
    OutputRoute* route;
    std::string name;
  };

  Effect add(const ShareSpec& spec, double now);

  // The sends one notification asks for, in route order. Wildcard matches create their
  // routes first; each creation adds a note ("dynamically creating outgoing route : ...").
  std::vector<Forward> route(const CMOOSMsg& msg, double now, std::vector<std::string>& notes);
  static void markSent(Forward& f, double now);

  // Echo suppression: a variable this pShare subscribes to by its exact name.
  bool sharesExactly(const std::string& var) const { return exact_.count(var) != 0; }

  // PSHARE_OUTPUT_SUMMARY: "SRC->DEST:HOST:PORT & ..., SRC2->..." sorted by variable.
  std::string summary() const;
  // The routing table as printed on start-up and after each change.
  std::string describe() const;
  bool empty() const { return plain_.empty() && wildcards_.empty(); }
  size_t routeCount() const;

  const std::map<std::string, std::list<OutputRoute>>& plain() const { return plain_; }

 private:
  struct Wildcard {
    std::string var_pattern;
    std::string app_pattern;
    ShareSpec spec;
    std::vector<std::string> created;  // variables it has made routes for
  };
  // Adds or renews a route of `var`; true if it was new.
  bool place(const std::string& var, const OutputRoute& r, double now, bool& restated_zero);
  static std::string wildcardDest(const Wildcard& w, const std::string& var);

  std::map<std::string, std::list<OutputRoute>> plain_;  // by source variable
  std::map<std::string, bool> exact_;                    // variables registered by name
  std::vector<Wildcard> wildcards_;
};
