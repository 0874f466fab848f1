// uXMS's console commands (users guide 53.6, Listing 84): one character at a time, from the
// keyboard or any other stream. '/' starts typing a filter and '+'/'-' a process ID; such
// a line ends with Return (Escape drops it) and shows below the report as a prompt.
#pragma once

#include <string>

#include "Scope.h"

class ConsoleKeys {
 public:
  explicit ConsoleKeys(Scope& scope) : scope_(scope) {}

  // Applies one character. True if the report should be written again now.
  bool onKey(char c);
  // The prompt line while one is being typed ("Include a process > [b]"), else "".
  std::string promptLine() const;

 private:
  enum class Prompt { None, Filter, Include, Exclude };
  bool onPromptKey(char c);
  void finishPrompt();
  void setContent(ContentMode mode);

  Scope& scope_;
  Prompt prompt_ = Prompt::None;
  std::string typed_;
  ContentMode resume_mode_ = ContentMode::Scoping;  // where 'h' and 'p' return to
};
