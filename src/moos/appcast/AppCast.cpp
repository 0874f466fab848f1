#include "AppCast.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "MBUtils.h"

namespace {

// Wire form (docs/moosapp.md): key=value fields joined by kFieldSep; message lines joined by
// kLineSep. Text that contains a separator gets a space inserted so it cannot split a field.
constexpr const char* kFieldSep = "!@#";
constexpr const char* kLineSep = "$@!";
constexpr size_t kBarWidth = 67;

std::string defuse(const std::string& text) {
  return findReplace(findReplace(text, kFieldSep, "!@ #"), kLineSep, "$@ !");
}

std::string timeText(double t) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f", t);
  return buf;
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
  for (RunWarning& w : run_warnings_)
    if (w.text == text) {
      ++w.count;
      return;
    }
  // Old warnings are kept; once the list is full newcomers are only counted.
  size_t real = run_warnings_.size();
  bool has_other = !run_warnings_.empty() && run_warnings_.back().text == kOtherRunWarnings;
  if (has_other) --real;
  if (real < max_run_warnings_) {
    auto pos = has_other ? run_warnings_.end() - 1 : run_warnings_.end();
    run_warnings_.insert(pos, RunWarning{text, 1});
  } else if (has_other) {
    ++run_warnings_.back().count;
  } else {
    run_warnings_.push_back(RunWarning{kOtherRunWarnings, 1});
  }
}

bool AppCast::retractRunWarning(const std::string& text) {
  auto it = std::find_if(run_warnings_.begin(), run_warnings_.end(),
                         [&](const RunWarning& w) { return w.text == text; });
  if (it == run_warnings_.end()) return false;
  run_warnings_.erase(it);
  return true;
}

void AppCast::addEvent(const std::string& text, double time) {
  events_.insert(events_.begin(), Event{time, text});
  if (events_.size() > max_events_) events_.pop_back();
  ++events_total_;
}

unsigned AppCast::getRunWarningCount() const {
  unsigned n = 0;
  for (const RunWarning& w : run_warnings_) n += w.count;
  return n;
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
    for (const RunWarning& w : run_warnings_) out << "[" << w.count << "]: " << w.text << "\n";
  }
  if (!config_warnings_.empty() || !run_warnings_.empty()) out << "\n";
  out << messages_;
  if (!messages_.empty() && messages_.back() != '\n') out << "\n";
  if (!events_.empty()) {
    out << bar << "\nMost Recent Events (" << events_total_ << "):\n" << bar << "\n";
    for (const Event& e : events_) out << "[" << timeText(e.time) << "]: " << e.text << "\n";
  }
  return out.str();
}

std::string AppCast::serialize() const {
  std::string s = "proc=" + defuse(proc_);
  auto field = [&](const std::string& key, const std::string& value) {
    s += kFieldSep + key + "=" + value;
  };
  field("node", defuse(node_));
  field("iter", std::to_string(iteration_));
  field("max_events", std::to_string(max_events_));
  field("max_rwarnings", std::to_string(max_run_warnings_));
  field("events_total", std::to_string(events_total_));
  for (const std::string& w : config_warnings_) field("cwarn", defuse(w));
  for (const RunWarning& w : run_warnings_)
    field("rwarn", std::to_string(w.count) + ":" + defuse(w.text));
  for (const Event& e : events_) {
    char t[64];
    std::snprintf(t, sizeof(t), "%.3f", e.time);
    field("event", std::string(t) + ":" + defuse(e.text));
  }
  field("messages", findReplace(defuse(messages_), "\n", kLineSep));
  return s;
}

std::optional<AppCast> AppCast::fromString(const std::string& text) {
  AppCast ac;
  bool has_proc = false, has_iter = false;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find(kFieldSep, pos);
    std::string item = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() + 1 : end + 3;
    size_t eq = item.find('=');
    if (eq == std::string::npos) continue;  // unknown shapes are skipped, not fatal
    std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    auto number = [](const std::string& digits, unsigned& out) {
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        return false;
      out = static_cast<unsigned>(std::strtoul(digits.c_str(), nullptr, 10));
      return true;
    };
    unsigned n = 0;
    if (key == "proc") {
      ac.proc_ = value;
      has_proc = true;
    } else if (key == "node") {
      ac.node_ = value;
    } else if (key == "iter") {
      if (!number(value, ac.iteration_)) return std::nullopt;
      has_iter = true;
    } else if (key == "max_events") {
      if (!number(value, n)) return std::nullopt;
      ac.max_events_ = std::clamp<size_t>(n, 1, kMaxListSize);
    } else if (key == "max_rwarnings") {
      if (!number(value, n)) return std::nullopt;
      ac.max_run_warnings_ = std::clamp<size_t>(n, 1, kMaxListSize);
    } else if (key == "events_total") {
      if (!number(value, ac.events_total_)) return std::nullopt;
    } else if (key == "cwarn") {
      ac.config_warnings_.push_back(value);
    } else if (key == "rwarn" || key == "event") {
      size_t colon = value.find(':');
      if (colon == std::string::npos) return std::nullopt;
      std::string head = value.substr(0, colon), rest = value.substr(colon + 1);
      if (key == "rwarn") {
        if (!number(head, n)) return std::nullopt;
        ac.run_warnings_.push_back({rest, n});
      } else {
        if (!isNumber(head)) return std::nullopt;
        ac.events_.push_back({std::atof(head.c_str()), rest});
      }
    } else if (key == "messages") {
      ac.messages_ = findReplace(value, kLineSep, "\n");
    }
  }
  if (!has_proc || !has_iter) return std::nullopt;
  return ac;
}
