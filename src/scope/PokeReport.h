// uPokeDB's before-and-after tables (users guide 56.5, Listing 92):
//
//   PRIOR to Poking the MOOSDB
//     VarName  (S)ource      (T)ime  VarValue
//     -------  ------------  ------  --------
//     DEPLOY   uTimerScript  1.92    "true"
//
// Times are seconds since the MOOSDB started; a variable the DB does not hold, or holds
// without ever having been written, shows n/a.
#pragma once

#include <string>
#include <vector>

#include "MOOSMsg.h"

inline constexpr const char* kPriorHeading = "PRIOR to Poking the MOOSDB";
inline constexpr const char* kAfterHeading = "AFTER Poking the MOOSDB";

// `heading` is the line above the table. `db_state` is the DB's answer to an ALL request (times
// relative to the DB start); one line per name in `vars`, in that order.
std::string pokeReport(const std::string& heading, const std::vector<std::string>& vars,
                       const MOOSMSG_LIST& db_state);
