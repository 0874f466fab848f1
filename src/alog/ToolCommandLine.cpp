#include "ToolCommandLine.h"

#include <sys/stat.h>

#include <iostream>
#include <limits>

#include "AlogNumber.h"
#include "AlogReader.h"
#include "OutputBuffer.h"

namespace {
constexpr std::string_view kRelease = "24.8";
}

bool handleCommonOption(const ToolInfo& tool, std::string_view arg) {
  if (arg == "--help" || arg == "-h") {
    std::cout << tool.usage;
    return true;
  }
  if (arg == "--version" || arg == "-v") {
    printVersion(tool);
    return true;
  }
  if (arg == "--web" || arg == "-w") {
    std::cout << "The " << tool.name << " documentation is the MOOS-IvP users guide, chapter \"The "
              << tool.name << " Tool\".\n";
    return true;
  }
  return false;
}

void printVersion(const ToolInfo& tool) {
  std::cout << tool.name << " (MOOS-IvP compatible, release " << kRelease << ")\n";
}

bool isAlogFileName(std::string_view arg) {
  return (arg.size() > 5 && arg.ends_with(".alog")) ||
         (arg.size() > 8 && arg.ends_with(".alog.gz"));
}

std::string alogStem(std::string_view path) {
  for (std::string_view suffix : {".alog.gz", ".alog"}) {
    if (path.ends_with(suffix)) return std::string(path.substr(0, path.size() - suffix.size()));
  }
  return std::string(path);
}

bool takeAlogFiles(std::string_view arg, std::string& in_file, std::string& out_file) {
  if (!isAlogFileName(arg)) return false;
  if (in_file.empty()) {
    in_file = arg;
  } else if (out_file.empty()) {
    out_file = arg;
  } else {
    return false;
  }
  return true;
}

bool optionValue(std::string_view arg, std::string_view name, std::string& value) {
  if (arg.size() <= name.size() || arg.substr(0, name.size()) != name || arg[name.size()] != '=') {
    return false;
  }
  value = std::string(arg.substr(name.size() + 1));
  return true;
}

bool numberOption(std::string_view arg, std::string_view name, double min, double& value) {
  std::string text;
  double parsed = 0;
  if (!optionValue(arg, name, text) || !parseAlogNumber(text, parsed) || parsed < min) return false;
  value = parsed;
  return true;
}

bool countOption(std::string_view arg, std::string_view name, size_t min, size_t& value) {
  double parsed = 0;
  // The size_t maximum rounds up to 2^64 as a double, so "<" keeps the cast defined.
  if (!numberOption(arg, name, static_cast<double>(min), parsed) ||
      parsed >= static_cast<double>(std::numeric_limits<size_t>::max())) {
    return false;
  }
  value = static_cast<size_t>(parsed);
  return true;
}

void reportBadArgument(const ToolInfo& tool, std::string_view arg) {
  std::cerr << tool.name << ": unrecognized argument: " << arg << " (see " << tool.name
            << " --help)\n";
}

bool reportInputDamage(const ToolInfo& tool, const AlogReader& reader) {
  bool damaged = false;
  if (reader.readFailed()) {
    std::cerr << tool.name << ": " << reader.error() << "\n";
    damaged = true;
  }
  if (reader.firstBadLine() != 0) {
    std::cerr << tool.name << ": " << reader.path()
              << ": damaged or truncated input, first bad line " << reader.firstBadLine() << " ("
              << reader.badLineCount() << " bad lines skipped)\n";
    damaged = true;
  }
  return damaged;
}

bool confirmOverwrite(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return true;
  std::cout << path << " exists. Replace? (y/n) " << std::flush;
  std::string answer;
  if (!std::getline(std::cin, answer)) return false;
  return !answer.empty() && (answer[0] == 'y' || answer[0] == 'Y');
}

bool openInput(const ToolInfo& tool, const std::string& path, AlogReader& reader) {
  if (path.empty()) {
    std::cerr << tool.name << ": no input .alog file given (see " << tool.name << " --help)\n";
    return false;
  }
  if (reader.open(path)) return true;
  std::cerr << tool.name << ": " << reader.error() << "\n";
  return false;
}

bool openOutput(const ToolInfo& tool, const std::string& path, bool force, OutputBuffer& out) {
  if (path.empty()) return true;
  if (!force && !confirmOverwrite(path)) return false;
  if (out.openFile(path)) return true;
  std::cerr << tool.name << ": " << out.error() << "\n";
  return false;
}

bool closeOutput(const ToolInfo& tool, OutputBuffer& out) {
  if (out.close()) return true;
  std::cerr << tool.name << ": " << out.error() << "\n";
  return false;
}
