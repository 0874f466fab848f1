// alogsplit: split an .alog file into one .klog file per variable.
#include <sys/stat.h>

#include <iostream>
#include <string>

#include "AlogReader.h"
#include "AlogSplitter.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogsplit in.alog [OPTIONS]

Synopsis:
  Split the given alog file into a directory, within which
  each MOOS variable is split into its own (klog) file
  containing only that variable. The split will also create
  a summary.klog file with summary information.

  Given file.alog, file_alvtmp/ directory will be created.
  Will not overwrite directory if previously created.

Standard Arguments:
  in.alog - The input logfile.

Options:
  -h,--help      Displays this help message
  -v,--version   Displays the current release version
  --verbose      Show output for successful operation
  --dir=DIR      Override the default dir with given dir.
  --max_fptrs=N  Set max number of OS file pointers allowed
                 to be open during splitting. Default 125.
  --detached=var:key  Split out key from complex var post
  --web,-w       Says where the full documentation is

Further Notes:
  (1) The order of arguments is irrelevant.
  (2) Returns 0 on success (or when the directory already
      exists), 1 on a bad command line, an unreadable input,
      a write error or a damaged/truncated input (first bad
      line on stderr).
  (3) See also: alogscan, alogrm, aloggrep, alogclip, alogview
)";

constexpr ToolInfo kTool{"alogsplit", kUsage};

}  // namespace

int main(int argc, char** argv) {
  SplitOptions options;
  std::string in_file, value;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "--verbose") {
      verbose = true;
    } else if (optionValue(arg, "--dir", options.dir)) {
    } else if (countOption(arg, "--max_fptrs", 1, options.max_open_files)) {
    } else if (optionValue(arg, "--detached", value) && addDetachedSpec(value, options)) {
    } else if (isAlogFileName(arg) && in_file.empty()) {
      in_file = arg;
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  if (options.dir.empty()) options.dir = defaultSplitDir(in_file);
  struct stat st;
  if (::stat(options.dir.c_str(), &st) == 0) {
    std::cerr << "alogsplit: " << options.dir << " already exists; not overwritten\n";
    return 0;
  }
  AlogSplitter splitter(options);
  std::string error;
  if (!splitter.run(reader, error, verbose ? &std::cout : nullptr)) {
    std::cerr << "alogsplit: " << error << "\n";
    return 1;
  }
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
