// alogcat: join .alog files of consecutive sessions into one log.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "AlogCatenator.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogcat file1.alog file2.alog [...] --new=out.alog [OPTIONS]

Synopsis:
  Concatenate alog files properly: files are ordered by their
  LOGSTART, the earliest header is kept, later files' entries
  are shifted onto the first file's clock (their entries with
  negative times are dropped). Overlapping files are refused.

Options:
  -h,--help       Displays this help message
  -v,--version    Displays the current release version
  -w,--web        Says where the full documentation is
  --new=FILE      The new alog file to create
  -f,--force      Overwrite an existing output file
  --verbose       Report progress

Returns 0 on success, 1 on a bad command line, an unreadable,
damaged or overlapping input, or an existing output.
)";

constexpr ToolInfo kTool{"alogcat", kUsage};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string out_file;
  bool force = false, verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (arg == "--verbose") {
      verbose = true;
    } else if (optionValue(arg, "--new", out_file)) {
    } else if (isAlogFileName(arg)) {
      files.push_back(arg);
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  if (files.empty() || out_file.empty()) {
    std::cerr << "alogcat: needs input .alog files and --new=out.alog (see alogcat --help)\n";
    return 1;
  }
  if (!force && std::filesystem::exists(out_file)) {
    // The original's words (its spelling too), on stdout.
    std::cout << "Output file [" << out_file << "] already exists. \n"
              << "Use the --force option to force an overwite.\n";
    return 1;
  }
  if (verbose) std::cout << "Performing a pre-check on the list of alog files...\n";
  AlogCatenator cat;
  std::string error;
  if (!cat.precheck(files, error)) {
    std::cerr << "alogcat: " << error << "\n";
    return 1;
  }
  OutputBuffer out;
  // The output was checked before the (possibly long) pre-check.
  if (!openOutput(kTool, out_file, true, out)) return 1;
  if (!cat.write(out, verbose ? &std::cout : nullptr, error)) {
    std::cerr << "alogcat: " << error << "\n";
    return 1;
  }
  if (!closeOutput(kTool, out)) return 1;
  if (verbose) std::cout << "Created new alog file: " << out_file << "\n";
  return 0;
}
