#include "ConsoleKeys.h"

#include <algorithm>

namespace {
constexpr size_t kHistoryStep = 5;
constexpr size_t kTruncStep = 5;
constexpr char kEscape = 27;
constexpr char kBackspace = 8;
constexpr char kDelete = 127;

void toggle(bool& b) { b = !b; }
}  // namespace

void ConsoleKeys::setContent(ContentMode mode) {
  ContentMode& current = scope_.settings().content_mode;
  if (current != ContentMode::Help && current != ContentMode::Procs) resume_mode_ = current;
  current = mode;
}

bool ConsoleKeys::onKey(char c) {
  if (prompt_ != Prompt::None) return onPromptKey(c);
  ScopeSettings& s = scope_.settings();
  switch (c) {
    case 's':
      toggle(s.display_source);
      break;
    case 't':
      toggle(s.display_time);
      break;
    case 'c':
      toggle(s.display_community);
      break;
    case 'v':
      toggle(s.display_virgins);
      break;
    case 'x':
      toggle(s.display_aux_source);
      break;
    case 'j':
      toggle(s.display_history_var);
      break;
    case 'w':
      toggle(s.wrap);
      break;
    case '\'':
    case '`':
      toggle(s.trunc);
      break;
    case 'd':
      setContent(ContentMode::Scoping);
      break;
    case 'z':
      setContent(ContentMode::History);
      break;
    case 'h':
      if (s.content_mode == ContentMode::Help)
        s.content_mode = resume_mode_;
      else
        setContent(ContentMode::Help);
      break;
    case 'R':
      if (s.content_mode == ContentMode::Help) s.content_mode = resume_mode_;
      break;
    case 'p':
      if (s.content_mode == ContentMode::Procs)
        s.content_mode = resume_mode_;
      else
        setContent(ContentMode::Procs);
      break;
    case '>':
      s.history_lines = std::min(s.history_lines + kHistoryStep, ScopeSettings::kMaxHistory);
      break;
    case '<':
      s.history_lines = std::max(s.history_lines - std::min(s.history_lines, kHistoryStep),
                                 ScopeSettings::kMinHistory);
      break;
    case '}':
      s.trunc = true;
      s.trunc_len = std::min(s.trunc_len + kTruncStep, ScopeSettings::kMaxTruncLen);
      break;
    case '{':
      s.trunc = true;
      s.trunc_len =
          std::max(s.trunc_len - std::min(s.trunc_len, kTruncStep), ScopeSettings::kMinTruncLen);
      break;
    case '/':
      prompt_ = Prompt::Filter;
      typed_.clear();
      break;
    case '?':
      s.filter.clear();
      break;
    case '+':
    case '-':
      prompt_ = c == '+' ? Prompt::Include : Prompt::Exclude;
      typed_.clear();
      setContent(ContentMode::Procs);
      break;
    case 'a':
      scope_.revertToStartup();
      break;
    case 'A':
      s.display_all = true;
      break;
    case 'u':
    case ' ':
      s.refresh_mode = RefreshMode::Paused;
      break;
    case 'r':
      s.refresh_mode = RefreshMode::Streaming;
      break;
    case 'e':
      s.refresh_mode = RefreshMode::Events;
      break;
    default:
      return false;  // unknown keys change nothing
  }
  return true;
}

bool ConsoleKeys::onPromptKey(char c) {
  if (c == '\n' || c == '\r') {
    finishPrompt();
  } else if (c == kEscape) {
    if (prompt_ != Prompt::Filter) scope_.settings().content_mode = resume_mode_;
    prompt_ = Prompt::None;
  } else if (c == kBackspace || c == kDelete) {
    if (!typed_.empty()) typed_.pop_back();
  } else if (static_cast<unsigned char>(c) >= ' ' && c != kDelete) {
    if (prompt_ == Prompt::Filter)
      typed_ += c;
    else
      typed_ = std::string(1, c);  // IDs are single characters
  }
  return true;
}

void ConsoleKeys::finishPrompt() {
  if (prompt_ == Prompt::Filter) {
    scope_.settings().filter = typed_;
  } else {
    const ProcessTable::Process* p = typed_.empty() ? nullptr : scope_.processes().byId(typed_[0]);
    if (p && prompt_ == Prompt::Include) scope_.includeProcess(p->name);
    if (p && prompt_ == Prompt::Exclude) scope_.excludeProcess(p->name);
    scope_.settings().content_mode = resume_mode_;
  }
  prompt_ = Prompt::None;
  typed_.clear();
}

std::string ConsoleKeys::promptLine() const {
  switch (prompt_) {
    case Prompt::Filter:
      return "Filter > [" + typed_ + "]";
    case Prompt::Include:
      return "Include a process > [" + typed_ + "]";
    case Prompt::Exclude:
      return "Exclude a process > [" + typed_ + "]";
    case Prompt::None:
      break;
  }
  return "";
}
