#include "ScopeSettings.h"

#include <algorithm>

#include "MBUtils.h"

std::optional<RefreshMode> refreshModeFromString(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "events") return RefreshMode::Events;
  if (t == "streaming") return RefreshMode::Streaming;
  if (t == "paused") return RefreshMode::Paused;
  return std::nullopt;
}

std::optional<ContentMode> contentModeFromString(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "scoping") return ContentMode::Scoping;
  if (t == "history") return ContentMode::History;
  if (t == "procs" || t == "processes") return ContentMode::Procs;
  if (t == "help") return ContentMode::Help;
  return std::nullopt;
}

std::string refreshModeName(RefreshMode mode) {
  switch (mode) {
    case RefreshMode::Streaming:
      return "STREAMING";
    case RefreshMode::Paused:
      return "PAUSED";
    case RefreshMode::Events:
      break;
  }
  return "EVENTS";
}

std::string contentModeName(ContentMode mode) {
  switch (mode) {
    case ContentMode::History:
      return "HISTORY";
    case ContentMode::Procs:
      return "PROCS";
    case ContentMode::Help:
      return "HELP";
    case ContentMode::Scoping:
      break;
  }
  return "SCOPING";
}

namespace {
void addNames(std::vector<std::string>& list, const std::string& comma_list) {
  for (const std::string& raw : parseString(comma_list, ',')) {
    std::string name = stripBlankEnds(raw);
    if (!name.empty() && std::find(list.begin(), list.end(), name) == list.end())
      list.push_back(name);
  }
}
}  // namespace

void ScopeSettings::addVars(const std::string& comma_list) { addNames(vars, comma_list); }
void ScopeSettings::addSources(const std::string& comma_list) { addNames(sources, comma_list); }

bool ScopeSettings::setTruncation(const std::string& text) {
  // The guide documents trunc_data both as a Boolean and as a length; both are accepted.
  bool on = false;
  if (setBooleanOnString(on, stripBlankEnds(text))) {
    trunc = on;
    return true;
  }
  unsigned len = 0;
  if (!setUIntOnString(len, stripBlankEnds(text))) return false;
  if (len == 0) {
    trunc = false;
    return true;
  }
  if (len < kMinTruncLen || len > kMaxTruncLen) return false;
  trunc = true;
  trunc_len = len;
  return true;
}
