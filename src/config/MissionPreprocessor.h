// nsplug's expansion of one template file (essentials.md §2.3-§2.5): `#include` with a
// search path and tagged sections, `#define`, the `#ifdef` family and macro expansion.
// Diagnostics are printed through NsplugMessages as they happen; a fatal one ends the run
// with exit status 1 and no text, as the original writes no output file then.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "MacroTable.h"
#include "NsplugMessages.h"

struct PreprocessorOptions {
  std::vector<std::string> search_path;  // tried after "." in this order
  bool strict = false;                   // undefined macros and mixed logic abort
  bool lenient = false;                  // keep partially expanded lines
  bool interactive = false;              // ask before going past an undefined macro
  bool impatient = false;                // ...and any answer but y/Y/Enter aborts
  std::optional<std::string> tag;        // expand only this `<tag>` section of the input
  // Reads one key for the interactive question; returns -1 at end of input.
  std::function<int()> read_key;
};

struct PreprocessResult {
  bool ok = false;
  std::string text;  // the expanded file when ok
};

class MissionPreprocessor {
 public:
  MissionPreprocessor(PreprocessorOptions options, MacroTable& macros, NsplugMessages& messages)
      : options_(std::move(options)), macros_(macros), messages_(messages) {}

  // Expands the file at `path`, naming it `display_name` in messages.
  PreprocessResult run(const std::string& path, const std::string& display_name);

 private:
  struct Abort {};  // thrown inside the recursion only; run() turns it into !ok

  enum class Level {
    IfdefTaken,
    IfdefPending,
    Done,
    IfndefTaken,
    IfndefPending,
    ElseTake,
    ElseSkip
  };

  struct Source {
    std::string name;  // as shown in messages
    std::optional<std::string> tag;
    std::vector<std::string> includers;  // innermost first
  };

  void processFile(const std::string& path, const Source& source);
  void processText(const std::string& text, const Source& source);
  void directive(const std::string& word, const std::string& rest, int line, const Source& source);
  void include(const std::string& argument, int line, const Source& source);
  void define(const std::string& rest, int line, const Source& source);
  bool ifdef(const std::string& word, const std::string& condition, int line);
  void emit(const std::string& raw, int line);
  std::string expandChecked(const std::string& raw, int line);
  std::optional<std::string> findInclude(const std::string& name) const;
  bool emitting() const;
  [[noreturn]] void fail(const Source& source, int line, const std::string& reason);

  PreprocessorOptions options_;
  MacroTable& macros_;
  NsplugMessages& messages_;
  std::vector<Level> levels_;  // shared by all files of the run, as in the original
  std::string out_;
};
