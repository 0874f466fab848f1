// Our alog tools against the original's, byte for byte: every row of
// ../shared/fixtures/logs/alpha_warp10/tools/golden/COMMANDS.tsv is one test case, named after
// the row. It runs the row's command line with our tools first on PATH, in a fresh folder
// holding the log (A) and the golden inputs/, and compares the exit status, stdout and every
// output file the row lists. Golden files over 1 MB are kept as "<sha256> <lines> <bytes>"
// plus the digest of each 5000-line chunk (lines joined by '\n'), folders as one
// "<name> <lines> <bytes> <sha256>" line per file; a mismatch names the first differing
// lines so the failure says where to look. CMake registers one CTest test per row
// (--run_test=<row>).
#include <boost/test/unit_test.hpp>
#include <fstream>
#include <sstream>
#include <vector>

#include "Sha256.h"
#include "ToolRun.h"

namespace fs = std::filesystem;

namespace {

const fs::path kGolden = fs::absolute(fixtures() / "alpha_warp10" / "tools" / "golden");
const fs::path kLog = fs::absolute(fixtures() / "alpha_warp10" / "alpha_warp10.alog");

struct GoldenRow {
  std::string name;
  std::string command;             // with A standing for the log
  std::vector<std::string> files;  // golden file names, "<row>.<output>[.sha256|.listing]"
  int status = 0;
};

// Where ours knowingly differs from the original (docs/alog-tools.md, "Golden rows still
// different"): the output that is not compared, and why. Everything else of the row is.
struct KnownDifference {
  std::string row;
  std::string output;         // as named in COMMANDS.tsv ("txt" is stdout)
  std::string file;           // one file of a folder output, or "" for the whole output
  bool colours_only = false;  // compare with every ANSI colour code made alike
  std::string why;
};
const std::vector<KnownDifference> kKnown = {
    {"split_default", "alpha_warp10_alvtmp", "summary.klog", false,
     "the original's summary.klog format is not known here (only its digest is kept)"},
    {"split_opts", "split", "summary.klog", false,
     "the original's summary.klog format is not known here (only its digest is kept)"},
    {"split_opts", "split", "NODE_REPORT_LOCAL.klog", false,
     "with --detached=NODE_REPORT_LOCAL:X:Y the original fills the variable's own file with "
     "the Y field's lines, losing the reports; ours keeps them"},
    {"pare_default", "pared.alog", "", false,
     "which lines the original pares is not recovered; ours pares as the guide says"},
    {"pare_default", "txt", "", false, "its count of pared lines follows from the above"},
    {"pare_full", "pared.alog", "", false,
     "which lines the original pares is not recovered; ours pares as the guide says"},
    {"pare_full", "txt", "", false,
     "its counts and its list of pare events (3 of the 27 marks, some twice) follow from the "
     "above"},
    {"scan_loglist", "txt", "", true,
     "the order in which the original hands out source colours under -l is not recovered"},
};

const KnownDifference* knownDifference(const std::string& row, const std::string& output,
                                       const std::string& file = "") {
  for (const auto& k : kKnown)
    if (k.row == row && k.output == output && k.file == file) return &k;
  return nullptr;
}

// Every ANSI colour code "ESC[3Nm" as "ESC[3?m": where colours are applied still counts.
std::string alikeColours(std::string text) {
  for (size_t at = text.find("\x1b[3"); at != std::string::npos; at = text.find("\x1b[3", at + 1))
    if (at + 4 < text.size() && text[at + 4] == 'm') text[at + 3] = '?';
  return text;
}

// The listing's lines without those of `file`.
std::string withoutFile(const std::string& listing_text, const std::string& file) {
  std::string out;
  std::istringstream in(listing_text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(file + " ", 0) != 0) out += line + "\n";
  return out;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) out.push_back(part);
  return out;
}

std::vector<GoldenRow> readRows() {
  std::vector<GoldenRow> rows;
  std::ifstream in(kGolden / "COMMANDS.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto cols = split(line, '\t');
    if (cols.size() != 4) continue;
    rows.push_back({cols[0], cols[1], split(cols[2], ','), std::stoi(cols[3])});
  }
  return rows;
}

// "A" as a word of the command line is the log.
std::string withLog(const std::string& command) {
  std::string out;
  for (size_t i = 0; i < command.size(); ++i) {
    const bool word_start = i == 0 || command[i - 1] == ' ';
    const bool word_end = i + 1 == command.size() || command[i + 1] == ' ';
    out += command[i] == 'A' && word_start && word_end ? kLog.filename().string()
                                                       : std::string(1, command[i]);
  }
  return out;
}

std::vector<std::string_view> linesOf(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t at = 0;
  while (at < text.size()) {
    const size_t nl = text.find('\n', at);
    const size_t end = nl == std::string_view::npos ? text.size() : nl;
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

size_t newlines(std::string_view text) { return std::count(text.begin(), text.end(), '\n'); }

// The first few lines where `got` and `want` differ, with their numbers.
std::string lineDiff(const std::string& got, const std::string& want) {
  const auto g = linesOf(got), w = linesOf(want);
  std::ostringstream os;
  int shown = 0;
  for (size_t i = 0; i < std::max(g.size(), w.size()) && shown < 6; ++i) {
    const std::string_view a = i < g.size() ? g[i] : "<none>", b = i < w.size() ? w[i] : "<none>";
    if (a == b) continue;
    os << "  line " << i + 1 << "\n    ours: " << a.substr(0, 300)
       << "\n    want: " << b.substr(0, 300) << "\n";
    ++shown;
  }
  if (shown == 0) os << "  (the texts differ only in a final newline)\n";
  os << "  ours " << g.size() << " lines / " << got.size() << " bytes, want " << w.size()
     << " lines / " << want.size() << " bytes\n";
  return os.str();
}

// Compares `got` with a .sha256 golden: whole-file digest, then the 5000-line chunks (the
// text from the start of line N to the newline before line N+5000, the last chunk to the end).
std::string shaDiff(const std::string& got, const std::string& golden_text) {
  const auto golden = linesOf(golden_text);
  if (golden.empty()) return "  empty golden digest file\n";
  const std::string summary =
      sha256Hex(got) + " " + std::to_string(newlines(got)) + " " + std::to_string(got.size());
  if (summary == golden[0]) return "";
  std::ostringstream os;
  os << "  ours: " << summary << "\n  want: " << golden[0] << "\n";
  std::vector<size_t> starts = {0};
  for (size_t i = 0; i < got.size(); ++i) {
    if (got[i] == '\n') starts.push_back(i + 1);
  }
  for (size_t c = 1; c < golden.size(); ++c) {
    const auto parts = split(std::string(golden[c]), ' ');
    if (parts.size() != 2) continue;
    const size_t first = std::stoul(parts[0]) - 1;
    if (first >= starts.size()) {
      os << "  ours has no line " << first + 1 << "\n";
      break;
    }
    const size_t end = first + 5000 < starts.size() ? starts[first + 5000] - 1 : got.size();
    if (sha256Hex(std::string_view(got).substr(starts[first], end - starts[first])) != parts[1]) {
      os << "  first differing chunk: lines " << first + 1 << ".." << first + 5000
         << "; ours start:\n";
      const auto lines = linesOf(std::string_view(got).substr(starts[first], end - starts[first]));
      for (size_t i = 0; i < std::min<size_t>(lines.size(), 3); ++i)
        os << "    " << lines[i].substr(0, 200) << "\n";
      break;
    }
  }
  return os.str();
}

std::string listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) {
    const std::string text = readFile(dir / n);
    out += n + " " + std::to_string(newlines(text)) + " " + std::to_string(text.size()) + " " +
           sha256Hex(text) + "\n";
  }
  return out;
}

void runRow(const GoldenRow& row) {
  ScratchDir dir;
  fs::create_symlink(kLog, dir.path / kLog.filename());
  for (const auto& input : fs::directory_iterator(kGolden / "inputs")) {
    fs::create_symlink(input.path(), dir.path / input.path().filename());
  }
  const std::string command = withLog(row.command);
  BOOST_TEST_MESSAGE(row.name << ": " << command);
  std::ofstream(dir.path / ".command") << command << "\n";
  const std::string shell = "cd '" + dir.path.string() + "' && PATH='" +
                            fs::absolute(binDir()).string() +
                            "':\"$PATH\" bash .command </dev/null >.stdout 2>.stderr";
  const int status = std::system(shell.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  BOOST_TEST(code == row.status, "exit status " << code << ", want " << row.status
                                                << "; stderr: " << readFile(dir.path / ".stderr"));
  for (const auto& golden : row.files) {
    BOOST_TEST_CONTEXT(golden) {
      std::string output = golden.substr(row.name.size() + 1);  // "<row>." dropped
      enum { Plain, Digest, Folder } kind = Plain;
      for (const auto& [suffix, k] : {std::pair{std::string(".sha256"), Digest},
                                      std::pair{std::string(".listing"), Folder}}) {
        if (output.size() > suffix.size() && output.ends_with(suffix)) {
          output.resize(output.size() - suffix.size());
          kind = k;
        }
      }
      const fs::path mine = dir.path / (output == "txt" ? ".stdout" : output);
      std::string want = readFile(kGolden / golden);
      if (kind == Folder) {
        BOOST_REQUIRE_MESSAGE(fs::is_directory(mine), mine.filename() << " is no folder");
        std::string got = listing(mine);
        for (const auto& k : kKnown) {
          if (k.row != row.name || k.output != output || k.file.empty()) continue;
          BOOST_TEST_MESSAGE("not compared: " << output << "/" << k.file << ": " << k.why);
          BOOST_TEST(fs::exists(mine / k.file), k.file << " was not written");
          got = withoutFile(got, k.file);
          want = withoutFile(want, k.file);
        }
        BOOST_TEST(got == want, "folder " << output << " differs:\n" << lineDiff(got, want));
        continue;
      }
      BOOST_REQUIRE_MESSAGE(fs::exists(mine), output << " was not written");
      std::string got = readFile(mine);
      if (const KnownDifference* k = knownDifference(row.name, output)) {
        BOOST_TEST_MESSAGE("known difference in " << output << ": " << k->why);
        if (!k->colours_only) continue;  // written, as checked above; its content is ours
        got = alikeColours(got);
        want = alikeColours(want);
      }
      if (kind == Digest) {
        const std::string diff = shaDiff(got, want);
        BOOST_TEST(diff.empty(), output << " differs:\n" << diff);
      } else {
        BOOST_TEST(got == want, output << " differs:\n" << lineDiff(got, want));
      }
    }
  }
}

// Registers one case per row when the program starts (as BOOST_AUTO_TEST_CASE does), so
// that --run_test=<row> picks one.
struct RowRegistrar {
  RowRegistrar() {
    auto& master = boost::unit_test::framework::master_test_suite();
    const auto rows = readRows();
    if (rows.empty()) {
      master.add(BOOST_TEST_CASE_NAME(
          [] { BOOST_FAIL("no rows in " << (kGolden / "COMMANDS.tsv")); }, "commands_tsv"));
    }
    for (const auto& row : rows) {
      master.add(BOOST_TEST_CASE_NAME([row] { runRow(row); }, row.name));
    }
  }
} const kRegistrar;

}  // namespace
