// Reader for `.moos` mission files (essentials.md §1): global `name = value` lines and
// `ProcessConfig = <name>` blocks, `//` comments (not inside the first quoted pair),
// `define:` lines and `${NAME}` expansion. Problems found while reading are kept as
// "file:line: what was expected" messages rather than thrown, because an app still runs
// with defaults when its mission file is imperfect.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

struct ConfigParam {
  std::string name;   // as written, blank ends trimmed
  std::string value;  // blank ends trimmed, internal white space kept, first quote pair removed
  int line = 0;       // 1-based line in the file
  // The same value with its double quotes kept, for parameters whose quotes carry meaning
  // (the original's "verbatim quoting" switched off, e.g. uTimerScript's `val="99"`).
  std::string quoted_value;
};

class MissionFile {
 public:
  // Reads `path`. Returns nothing (and sets `error`) only if the file cannot be read.
  static std::optional<MissionFile> load(const std::string& path, std::string& error);
  // Parses text as if it came from a file named `name`.
  static MissionFile fromString(const std::string& text, const std::string& name = "<string>");

  const std::string& path() const { return path_; }

  // Global lookup: the first `name = value` line anywhere in the file whose name matches
  // case-insensitively; white space removed from the value, as the original does.
  std::optional<std::string> global(const std::string& name) const;
  std::optional<double> globalDouble(const std::string& name) const;
  // Globals outside any block, in file order (for tools that list or rewrite them).
  const std::vector<ConfigParam>& globals() const { return globals_; }

  bool hasBlock(const std::string& process) const;
  // The parameters of the first `ProcessConfig = <process>` block (name compared
  // case-insensitively), in file order. Empty if there is no such block.
  std::vector<ConfigParam> block(const std::string& process) const;
  // First occurrence of `name` in the block, case-insensitive.
  std::optional<std::string> blockValue(const std::string& process, const std::string& name) const;
  // Names of all ProcessConfig blocks, in file order.
  std::vector<std::string> blockNames() const;

  // Every line that holds something, in file order: comment removed, ${} expanded, blank
  // ends stripped, double quotes kept (pAntler's primary sends these to its drones).
  const std::vector<std::string>& validLines() const { return valid_lines_; }

  // "file:line: message" for each syntax problem found while reading.
  const std::vector<std::string>& problems() const { return problems_; }

  // "file:line" for messages about a parameter.
  std::string where(int line) const { return path_ + ":" + std::to_string(line); }

 private:
  struct Block {
    std::string name;
    int line = 0;
    std::vector<ConfigParam> params;
  };
  void parse(const std::string& text);
  // Replaces ${NAME} in `line` (line `number` of the file); problems are recorded if `report`.
  void expandDefines(std::string& line, const std::map<std::string, std::string>& defines,
                     int number, bool report);
  const Block* findBlock(const std::string& process) const;

  std::string path_;
  std::vector<ConfigParam> all_;  // every `name = value` line, blocks included (global lookup)
  std::vector<ConfigParam> globals_;
  std::vector<Block> blocks_;
  std::vector<std::string> problems_;
  std::vector<std::string> valid_lines_;
};
