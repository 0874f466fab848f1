// alogavg: per distinct x, the mean, min, max and standard deviation of y.
#include <fstream>
#include <iostream>
#include <string>

#include "ToolCommandLine.h"
#include "XYAverager.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogavg file.txt [OPTIONS]

Synopsis:
  Read two white-space separated columns, x and y, and for each
  distinct x print: x, the mean, minimum and maximum of y, and
  the (population) standard deviation of y, ordered by x.

Options:
  -h,--help      Displays this help message
  -v,--version   Displays the current release version
  -w,--web       Says where the full documentation is
  --noformat     Separate columns by a single blank (no padding)
  -np,--negpos   Print the mean's distance to the minimum and
                 to the maximum instead of those two

Returns 0 on success, 1 on a bad command line, an unreadable
input or a line that is not two numbers (first bad line on
stderr; the readable lines are still averaged).
)";

constexpr ToolInfo kTool{"alogavg", kUsage};

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  bool padded = true, spread = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "--noformat") {
      padded = false;
    } else if (arg == "-np" || arg == "--negpos") {
      spread = true;
    } else if (!arg.empty() && arg[0] != '-' && file.empty()) {
      file = arg;
    } else {
      // The original's words, on stdout; it has no --file= (the guide's text notwithstanding).
      std::cout << "Unhandled command line argument: " << arg << "\n"
                << "Use --help for usage. Exiting.   \n";
      return 1;
    }
  }
  if (file.empty()) {
    std::cerr << "alogavg: no input file given (see alogavg --help)\n";
    return 1;
  }
  std::ifstream in(file);
  if (!in) {
    std::cerr << "alogavg: cannot open " << file << "\n";
    return 1;
  }
  XYAverager averager;
  uint64_t line_number = 0, first_bad = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (!averager.addLine(line) && first_bad == 0) first_bad = line_number;
  }
  averager.print(std::cout, padded, spread);
  if (first_bad != 0) {
    std::cerr << "alogavg: " << file << ": first bad line " << first_bad << "\n";
    return 1;
  }
  return 0;
}
