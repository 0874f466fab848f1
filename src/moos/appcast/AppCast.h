// An appcast (users guide ch. 89-91): an app's status report made of configuration
// warnings, run warnings (each with a count), free-form message lines and time-stamped
// events. It renders to the terminal text that apps print and uMAC shows, and serialises to
// the one-line string published as APPCAST, in the original's form so that the original's
// viewers read ours and ours read theirs (format in docs/moosapp.md).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

class AppCast {
 public:
  struct Event {
    std::optional<double> time;  // seconds since the app started; none: reported before
    std::string text;
    bool operator==(const Event&) const = default;
  };
  struct RunWarning {
    std::string text;
    unsigned count = 0;
    bool operator==(const RunWarning&) const = default;
  };

  static constexpr size_t kMaxConfigWarnings = 100;
  static constexpr size_t kMaxListSize = 100;  // cap for max_events / max_run_warnings
  static constexpr const char* kOtherRunWarnings = "Other Run Warnings";
  static constexpr size_t kBarWidth = 67;  // the report's "====" bars; viewers align to it

  void setProcName(const std::string& name) { proc_ = name; }
  void setNodeName(const std::string& name) { node_ = name; }
  void setIteration(unsigned iter) { iteration_ = iter; }
  // Both clamp to [1, kMaxListSize].
  void setMaxEvents(size_t n);
  void setMaxRunWarnings(size_t n);

  const std::string& getProcName() const { return proc_; }
  const std::string& getNodeName() const { return node_; }
  unsigned getIteration() const { return iteration_; }
  size_t getMaxEvents() const { return max_events_; }
  size_t getMaxRunWarnings() const { return max_run_warnings_; }

  // Beyond kMaxConfigWarnings, further ones are ignored.
  void addConfigWarning(const std::string& text);
  // A repeated text increments its count; a new text once the list is full counts under
  // kOtherRunWarnings instead.
  void addRunWarning(const std::string& text);
  // Removes a run warning (e.g. a missing process came back). False if absent.
  bool retractRunWarning(const std::string& text);
  // Newest first; beyond max_events the oldest are dropped. A negative time (an event from
  // before the app's clock started) is kept without a time, as the original shows it.
  void addEvent(const std::string& text, double time);
  void setMessages(const std::string& text) { messages_ = text; }

  const std::vector<std::string>& getConfigWarnings() const { return config_warnings_; }
  // In text order, as the original keeps them.
  std::vector<RunWarning> getRunWarnings() const;
  const std::vector<Event>& getEvents() const { return events_; }  // newest first
  const std::string& getMessages() const { return messages_; }
  size_t getConfigWarningCount() const { return config_warnings_.size(); }
  // Run warnings reported (repeats included) and still standing.
  unsigned getRunWarningCount() const { return run_warning_total_; }
  // Events reported over the app's life (shown in "Most Recent Events (N):").
  unsigned getEventCount() const { return events_total_; }

  // The report exactly as printed to the terminal and rendered by uMAC.
  std::string getFormattedString() const;
  // The header line alone: "<proc> <node>   <cfg>/<run>(<iter>)" padded to the bar width.
  std::string getHeaderLine() const;

  // The original's one-line wire form, and its inverse (nothing on malformed input).
  std::string serialize() const;
  static std::optional<AppCast> fromString(const std::string& text);

  bool operator==(const AppCast&) const = default;

 private:
  std::string proc_;
  std::string node_;
  unsigned iteration_ = 0;
  size_t max_events_ = 8;
  size_t max_run_warnings_ = 10;
  unsigned events_total_ = 0;
  unsigned run_warning_total_ = 0;
  std::vector<std::string> config_warnings_;
  std::map<std::string, unsigned> run_warnings_;  // text -> count
  std::vector<Event> events_;
  std::string messages_;
};
