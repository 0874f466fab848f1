#include "AppCast.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "MBUtils.h"

namespace {

// The original's wire form (docs/moosapp.md): fields joined by kFieldSep, the items of a
// list field (message lines, warnings, events) joined by kItemSep.
constexpr const char* kFieldSep = "!@#";
constexpr const char* kItemSep = "!@";

std::string timeText(double t) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f", t);
  return buf;
}

// "[12.34]: text", or the bare text for an event without a time.
std::string eventText(const AppCast::Event& e) {
  return e.time ? "[" + timeText(*e.time) + "]: " + e.text : e.text;
}

// The original writes texts as they are, so a text holding a separator breaks its
// appcast for every viewer. Ours keep such texts readable: "!@" inside an item becomes
// "! @", and an item that begins with '#' (which after the join would read "!@#") gets a
// space before it. Ordinary texts are written byte for byte as the original writes them.
std::string joinItems(const std::vector<std::string>& items) {
  std::string joined;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) joined += kItemSep;
    joined += findReplace(items[i], kItemSep, "! @");
  }
  return findReplace(joined, kFieldSep, "!@ #");
}

bool parseCount(const std::string& digits, unsigned& out) {
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = static_cast<unsigned>(std::strtoul(digits.c_str(), nullptr, 10));
  return true;
}

// "[12.34]: text" -> time and text; anything else is a text without a time.
AppCast::Event parseEvent(const std::string& item) {
  if (item.size() > 4 && item[0] == '[') {
    size_t close = item.find("]: ");
    if (close != std::string::npos) {
      std::string number = item.substr(1, close - 1);
      if (isNumber(number)) return {std::atof(number.c_str()), item.substr(close + 3)};
    }
  }
  return {std::nullopt, item};
}

}  // namespace

void AppCast::setMaxEvents(size_t n) {
  max_events_ = std::clamp<size_t>(n, 1, kMaxListSize);
  if (events_.size() > max_events_) events_.resize(max_events_);
}

void AppCast::setMaxRunWarnings(size_t n) {
  max_run_warnings_ = std::clamp<size_t>(n, 1, kMaxListSize);
}

void AppCast::addConfigWarning(const std::string& text) {
  if (config_warnings_.size() < kMaxConfigWarnings) config_warnings_.push_back(text);
}

void AppCast::addRunWarning(const std::string& text) {
  ++run_warning_total_;
  if (auto it = run_warnings_.find(text); it != run_warnings_.end()) {
    ++it->second;
    return;
  }
  // Old warnings are kept; once the list is full newcomers are only counted.
  const size_t real = run_warnings_.size() - run_warnings_.count(kOtherRunWarnings);
  ++run_warnings_[real < max_run_warnings_ ? text : std::string(kOtherRunWarnings)];
}

bool AppCast::retractRunWarning(const std::string& text) {
  auto it = run_warnings_.find(text);
  if (it == run_warnings_.end()) return false;
  run_warning_total_ -= std::min(run_warning_total_, it->second);
  run_warnings_.erase(it);
  return true;
}

void AppCast::addEvent(const std::string& text, double time) {
  events_.insert(events_.begin(), Event{time >= 0 ? std::optional(time) : std::nullopt, text});
  if (events_.size() > max_events_) events_.pop_back();
  ++events_total_;
}

std::vector<AppCast::RunWarning> AppCast::getRunWarnings() const {
  std::vector<RunWarning> out;
  for (const auto& [text, count] : run_warnings_) out.push_back({text, count});
  return out;
}

std::string AppCast::getHeaderLine() const {
  std::string left = proc_ + " " + node_;
  std::string right = std::to_string(getConfigWarningCount()) + "/" +
                      std::to_string(getRunWarningCount()) + "(" + std::to_string(iteration_) + ")";
  size_t used = left.size() + right.size();
  return left + std::string(used + 1 < kBarWidth ? kBarWidth - used : 1, ' ') + right;
}

std::string AppCast::getFormattedString() const {
  std::string bar(kBarWidth, '=');
  std::ostringstream out;
  out << bar << "\n" << getHeaderLine() << "\n" << bar << "\n";
  if (!config_warnings_.empty()) {
    size_t n = config_warnings_.size();
    out << "Configuration Warnings: " << n << "\n";
    for (size_t i = 0; i < n; ++i)
      out << "[" << i + 1 << " of " << n << "]: " << config_warnings_[i] << "\n";
  }
  if (!run_warnings_.empty()) {
    out << "Runtime Warnings: " << getRunWarningCount() << "\n";
    for (const auto& [text, count] : run_warnings_) out << "[" << count << "]: " << text << "\n";
  }
  if (!config_warnings_.empty() || !run_warnings_.empty()) out << "\n";
  out << messages_;
  if (!messages_.empty() && messages_.back() != '\n') out << "\n";
  if (!events_.empty()) {
    out << bar << "\nMost Recent Events (" << events_total_ << "):\n" << bar << "\n";
    for (const Event& e : events_) out << eventText(e) << "\n";
  }
  return out.str();
}

// proc=P!@#iter=I!@#node=N!@#iter=I!@#messages=M!@#[config_warnings=C]!@#events_total=E
// !@#[events=V]!@#run_warning_total=R!@#[run_warnings=W], the bracketed parts empty when
// the list is: the order and the empty fields are the original's.
std::string AppCast::serialize() const {
  const std::string iter = std::to_string(iteration_);
  // "a\nb\n" is the lines a, b and an empty last one: "a!@b!@", as the original writes it.
  const std::vector<std::string> lines = parseString(messages_, '\n');
  std::vector<std::string> events, warnings;
  for (auto it = events_.rbegin(); it != events_.rend(); ++it) events.push_back(eventText(*it));
  for (const auto& [text, count] : run_warnings_)
    warnings.push_back(std::to_string(count) + ":" + text);
  auto listField = [](const char* key, const std::vector<std::string>& items) {
    return items.empty() ? std::string() : std::string(key) + "=" + joinItems(items);
  };
  std::string s;
  s += "proc=" + joinItems({proc_});
  s += kFieldSep + std::string("iter=") + iter;
  s += kFieldSep + std::string("node=") + joinItems({node_});
  s += kFieldSep + std::string("iter=") + iter;
  s += kFieldSep + std::string("messages=") + joinItems(lines);
  s += kFieldSep + listField("config_warnings", config_warnings_);
  s += kFieldSep + std::string("events_total=") + std::to_string(events_total_);
  s += kFieldSep + listField("events", events);
  s += kFieldSep + std::string("run_warning_total=") + std::to_string(run_warning_total_);
  s += kFieldSep + listField("run_warnings", warnings);
  return s;
}

std::optional<AppCast> AppCast::fromString(const std::string& text) {
  AppCast ac;
  bool has_proc = false, has_iter = false;
  for (const std::string& field : parseString(text, kFieldSep)) {
    size_t eq = field.find('=');
    if (eq == std::string::npos) continue;  // empty list fields, unknown shapes
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    if (key == "proc") {
      ac.proc_ = value;
      has_proc = true;
    } else if (key == "node") {
      ac.node_ = value;
    } else if (key == "iter") {
      if (!parseCount(value, ac.iteration_)) return std::nullopt;
      has_iter = true;
    } else if (key == "messages") {
      ac.messages_ = findReplace(value, kItemSep, "\n");
    } else if (key == "config_warnings") {
      ac.config_warnings_ = parseString(value, kItemSep);
    } else if (key == "events_total") {
      if (!parseCount(value, ac.events_total_)) return std::nullopt;
    } else if (key == "events") {
      // Oldest first on the wire, newest first in the list.
      std::vector<std::string> items = parseString(value, kItemSep);
      for (auto it = items.rbegin(); it != items.rend(); ++it)
        ac.events_.push_back(parseEvent(*it));
    } else if (key == "run_warning_total") {
      if (!parseCount(value, ac.run_warning_total_)) return std::nullopt;
    } else if (key == "run_warnings") {
      for (const std::string& item : parseString(value, kItemSep)) {
        size_t colon = item.find(':');
        unsigned count = 0;
        if (colon == std::string::npos || !parseCount(item.substr(0, colon), count))
          return std::nullopt;
        ac.run_warnings_[item.substr(colon + 1)] += count;
      }
    }
  }
  if (!has_proc || !has_iter) return std::nullopt;
  // The sender's list size is not on the wire; keep every event it sent.
  if (ac.events_.size() > kMaxListSize) ac.events_.resize(kMaxListSize);
  ac.max_events_ = std::max(ac.max_events_, ac.events_.size());
  return ac;
}
