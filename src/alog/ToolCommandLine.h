// What every alog tool's command line shares: --help/-h, --version/-v, --web/-w, telling
// .alog file names from other words, and the damage report at the end of a run.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

class AlogReader;
class OutputBuffer;

struct ToolInfo {
  std::string_view name;   // e.g. "aloggrep"
  std::string_view usage;  // the full --help text
};

// Handles --help/-h, --version/-v and --web/-w: prints and returns true (exit 0).
bool handleCommonOption(const ToolInfo& tool, std::string_view arg);

void printVersion(const ToolInfo& tool);

// "x.alog" or "x.alog.gz" (the tools read both).
bool isAlogFileName(std::string_view arg);

// "dir/x.alog" or "dir/x.alog.gz" -> "dir/x", for the names of files made from a log.
std::string alogStem(std::string_view path);

// The tools' in.alog [out.alog] convention: the first .alog name is the input, the second
// the output. True if `arg` was taken as one of them.
bool takeAlogFiles(std::string_view arg, std::string& in_file, std::string& out_file);

// For options written "--name=value": true and `value` set when `arg` has that prefix.
bool optionValue(std::string_view arg, std::string_view name, std::string& value);

// For "--name=N": true and `value` set when N is a number (parseAlogNumber) no smaller
// than `min`.
bool numberOption(std::string_view arg, std::string_view name, double min, double& value);

// For "--name=N" giving a count: as numberOption, the fraction dropped; a count too large
// for a size_t is refused rather than wrapped.
bool countOption(std::string_view arg, std::string_view name, size_t min, size_t& value);

// Prints "<tool>: unrecognized argument: X" with a pointer to --help on stderr.
void reportBadArgument(const ToolInfo& tool, std::string_view arg);

// After a run: if the reader met damage, says so on stderr (file and first bad line) and
// returns true so the tool exits non-zero. Also reports read errors.
bool reportInputDamage(const ToolInfo& tool, const AlogReader& reader);

// Asks on the terminal before overwriting an existing file; true to go ahead.
bool confirmOverwrite(const std::string& path);

// Opens the input log; when `path` is empty (none was given on the command line) or it
// cannot be opened, says so on stderr and returns false.
bool openInput(const ToolInfo& tool, const std::string& path, AlogReader& reader);

// Points `out` at `path` (stdout when empty), asking before replacing a file unless
// `force`; on failure says why on stderr and returns false.
bool openOutput(const ToolInfo& tool, const std::string& path, bool force, OutputBuffer& out);

// Flushes and closes `out`; false (reported on stderr) if any write failed.
bool closeOutput(const ToolInfo& tool, OutputBuffer& out);
