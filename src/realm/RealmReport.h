// The body of a realmcast (users guide 68.4.1, 68.5): the channel's name, the node and the
// report count between bars, then the channel's Subscriptions and Publications, one row per
// variable (sorted): Variable, Source, Time, Comm, Value. Times are seconds since pRealm
// started, or since 1970 with `utc`; a variable never written shows "never" and "-". An
// APPCAST or REALMCAST value shows as "formatted report" (it is a whole report). The format
// flags drop columns, the Subscriptions block or the never-written rows, and wrap or cut
// long values.
#pragma once

#include <string>
#include <vector>

#include "CommunityShadow.h"
#include "RealmCastRequest.h"

struct RealmReportOptions {
  RealmCastFormat format;
  size_t wrap_length = 90;
  size_t trunc_length = 270;
  double start_time = 0;  // MOOS time pRealm started; relative times count from it
};

std::vector<std::string> realmReportLines(const CommunityShadow& shadow, const std::string& channel,
                                          unsigned count, const RealmReportOptions& options);
