// alogpare: drop bulky entries away from events of interest.
#include <iostream>
#include <string>

#include "AlogParer.h"
#include "AlogReader.h"
#include "MBUtils.h"
#include "NumberFormat.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogpare in.alog [out.alog] [OPTIONS]

Synopsis:
  Pare back the given alog file in a two-pass manner.
  First pass detects events defined by given mark vars.
  The second pass removes lines with vars on the pare
  list if they are not within pare_window seconds of
  an event line. It also removes lines with vars on the
  hitlist unconditionally. Latter could also be done
  with alogrm. The original alog file is not altered.
  Without out.alog the result goes to stdout.

Options:
  -h,--help          Displays this help message
  -v,--version       Display current release version
  -f,--force         Overwrite an existing output file
  --verbose          Enable verbose output
  --markvars=<L>     Comma-separated list of mark vars
  --hitvars=<L>      Comma-separated list of hit vars
  --parevars=<L>     Comma-separated list of pare vars
  --pare_window=<N>  Set window to N seconds (default 30)
  Lists take '*' and '?' wildcards (VIEW_*,*ITER_GAP).

Examples:
  alogpare --markvars=ENCOUNTER --parevars=BHV_IPF original.alog smaller.alog
  alogpare --markvars=ENCOUNTER --parevars=BHV_IPF,VIEW_*
           --hitvars=*ITER_GAP,*ITER_LEN,DB_QOS --pare_window=10 in.alog out.alog

Returns 0 on success, 1 on a bad command line, an unreadable
input or a damaged/truncated input (first bad line on stderr).
)";

constexpr ToolInfo kTool{"alogpare", kUsage};

}  // namespace

int main(int argc, char** argv) {
  PareOptions options;
  std::string in_file, out_file, value;
  bool verbose = false, force = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "--verbose") {
      verbose = true;
    } else if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (optionValue(arg, "--markvars", value)) {
      options.mark_vars.addList(value);
    } else if (optionValue(arg, "--hitvars", value)) {
      options.hit_vars.addList(value);
    } else if (optionValue(arg, "--parevars", value)) {
      options.pare_vars.addList(value);
    } else if (numberOption(arg, "--pare_window", 0, options.window)) {
    } else if (takeAlogFiles(arg, in_file, out_file)) {
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader first, second;
  if (!openInput(kTool, in_file, first) || !openInput(kTool, in_file, second)) return 1;
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force, out)) return 1;
  // The original's progress and report, on stdout when the pared log goes to a file.
  std::ostream& os = out_file.empty() ? std::cerr : std::cout;
  AlogParer parer(options);
  if (verbose) os << "Gathering timestamps from file: " << in_file << "\n";
  if (!verbose) os << "Paring Phase 1... " << std::flush;
  parer.findMarks(first, verbose ? &os : nullptr);
  if (verbose) os << "Paring variables from file: " << in_file << "\n";
  if (!verbose) os << "Phase 2... " << std::flush;
  parer.pare(second, out, verbose ? &os : nullptr);
  if (!closeOutput(kTool, out)) return 1;
  const PareTally& t = parer.tally();
  const uint64_t gone = t.pared + t.hit;
  os << withCommas(gone) << " lines pared. (" << percentOf(gone, second.lineNumber()) << "%) ["
     << t.marks << "]\n";
  if (verbose) {
    os << "Total Pare Events: " << parer.marks().size() << "\n";
    for (size_t i = 0; i < parer.marks().size(); ++i)
      os << "[" << i << "]: " << doubleToString(parer.marks()[i], 3) << "\n";
  }
  return reportInputDamage(kTool, second) ? 1 : 0;
}
