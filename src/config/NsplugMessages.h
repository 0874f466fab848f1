// The diagnostics nsplug prints, in the wording of essentials.md §2.2-§2.6. They go to one
// stream (stdout for the program), coloured only when that stream is a terminal.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

class NsplugMessages {
 public:
  NsplugMessages(std::ostream& out, std::string input, std::string output, bool colour = false)
      : out_(out), input_(std::move(input)), output_(std::move(output)), colour_(colour) {}

  std::ostream& stream() { return out_; }

  // `line` is the number inside the file being read, but the header always names the
  // top-level input, as the original does.
  void undefinedMacro(int line, const std::string& expanded);
  void mixedLogic(int line, const std::string& directive_line, bool strict);
  void redefined(const std::string& name, const std::string& old_value,
                 const std::string& new_value, int line, const std::string& file);
  // `includers` lists the including files, innermost first.
  void directiveError(const std::string& file, int line, const std::string& reason,
                      const std::vector<std::string>& includers);
  void macroFileError(int index, const std::string& line);

 private:
  void header(const char* colour);
  const char* colour(const char* code) const { return colour_ ? code : ""; }

  std::ostream& out_;
  std::string input_;
  std::string output_;
  bool colour_;
};
