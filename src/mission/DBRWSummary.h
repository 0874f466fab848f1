// The MOOSDB's DB_RWSUMMARY posting: for each connected app, what it subscribes to and what
// it has published ("app=sub:sub&pub:pub,app2=...", docs/moosdb.md).
#pragma once

#include <string>
#include <vector>

struct AppReadWrite {
  std::string app;
  std::vector<std::string> subscribes;
  std::vector<std::string> publishes;
};

// Entries without an app name are skipped, so garbage yields an empty list, never a throw.
std::vector<AppReadWrite> parseDBRWSummary(const std::string& summary);
