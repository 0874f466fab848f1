// APPCAST_REQ handling (users guide ch. 92.5-92.7): parsing a request
// "node=<n>,app=<a>,duration=<s>,key=<k>,thresh=<any|run_warning>", and the per-key
// bookkeeping that decides whether an appcast is wanted now.
#pragma once

#include <map>
#include <optional>
#include <string>

struct AppCastRequest {
  std::string node;
  std::string app;
  double duration = 3;  // seconds, clamped to [0, 30]
  std::string key;
  bool run_warning_only = false;  // thresh=run_warning

  // Nothing if a field is missing or malformed.
  static std::optional<AppCastRequest> parse(const std::string& text);
  // node/app equal to ours (case-insensitive), or "any"/"all".
  bool matches(const std::string& my_node, const std::string& my_app) const;
};

class AppCastRequests {
 public:
  // Records (or refreshes) the request under its key, valid until now + duration.
  void add(const AppCastRequest& request, double now);
  // appcast_requested = unexpired && (thresh any || a run warning newer than the last
  // appcast sent to that key), over all keys.
  bool requested(double now, unsigned run_warning_count) const;
  // After an appcast was published: every key has now seen `run_warning_count`.
  void published(unsigned run_warning_count);
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double expires = 0;
    bool run_warning_only = false;
    unsigned seen_run_warnings = 0;
  };
  std::map<std::string, Entry> entries_;
};
