// Everything that shapes uXMS's report (users guide 53.2-53.6): what is scoped, which
// columns show, how values are cut, when reports are written. The mission file sets it
// first, the command line overrides it, console keys change it at run time.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ColorMap.h"

enum class RefreshMode { Events, Streaming, Paused };
enum class ContentMode { Scoping, History, Procs, Help };

// "events", "streaming", "paused" (any case) / "scoping", "history", "procs", "help".
std::optional<RefreshMode> refreshModeFromString(const std::string& text);
std::optional<ContentMode> contentModeFromString(const std::string& text);
std::string refreshModeName(RefreshMode mode);  // upper case, as in the report header
std::string contentModeName(ContentMode mode);

struct ScopeSettings {
  static constexpr size_t kDefaultTruncLen = 40;  // when truncation is switched on by key
  static constexpr size_t kMinTruncLen = 10, kMaxTruncLen = 1000;
  static constexpr size_t kMinWrapLen = 10, kMaxWrapLen = 120;
  static constexpr size_t kMinHistory = 5, kMaxHistory = 100;

  std::vector<std::string> vars;     // the scope list (var = ...)
  std::vector<std::string> sources;  // apps whose variables are all scoped (source = ...)
  std::string history_var;

  bool display_source = false;
  bool display_time = false;
  bool display_community = false;
  bool display_aux_source = false;
  bool display_virgins = true;
  bool display_empty_strings = true;
  bool display_history_var = true;
  bool display_all = false;
  std::string filter;  // substring of the variable name; empty shows all

  RefreshMode refresh_mode = RefreshMode::Events;
  ContentMode content_mode = ContentMode::Scoping;

  bool trunc = false;
  size_t trunc_len = kDefaultTruncLen;
  bool wrap = false;
  size_t wrap_len = 45;
  size_t history_lines = 40;
  double term_report_interval = 0.6;  // real seconds, [0, 10]

  ColorMap colors;

  // Adds names (a comma list) to the scope list, skipping blanks and repeats.
  void addVars(const std::string& comma_list);
  void addSources(const std::string& comma_list);
  // `trunc_data = N` / --trunc=N: N in [10, 1000] switches truncation on at N; 0 off.
  // `true`/`false` switch it on (at the current length) or off.
  bool setTruncation(const std::string& text);
};
