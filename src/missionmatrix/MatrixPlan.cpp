#include "MatrixPlan.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "MBUtils.h"

namespace fs = std::filesystem;

const char* const kMatrixHelp = R"(Usage: pMissionMatrix MISSION... [OPTIONS]

Runs missions many times over a grid of launch.sh arguments, several at a time, each run in a
folder of its own, and writes a results table (results.csv and summary.txt). MISSION is a
folder with a launch.sh: one of ours (missions/*, run to its grade) or one in the original's
style (its launch.sh --xlaunched --nogui, polled with uQueryDB, stopped with ktm).

Options:
  --runs=N, -n N          run every cell N times (default 1)
  --jobs=K, -j K          K runs at a time (default 1)
  --arg=A                 an argument for every run's launch.sh (repeatable); {run} and {rep}
                          are replaced by the run's number and its repetition
  --vary=A|B|...          a grid dimension: one run per alternative (repeatable: the grid is
                          every combination); {1..8} and {x,y} expand inside an alternative
  --out=DIR               where the runs and the table go (default ./matrix_<date>_<time>)
  --timeout=SECS          real seconds a run may take before it is stopped (default 1800)
  --var=NAME              a result column: NAME's last value in the run's logs (repeatable)
  --finish=COND           original style: the condition that ends a run
                          (default "MISSION_EVALUATED = true")
  --query=FILE.moos       original style: the mission file uQueryDB reads (default: the
                          run's targ_shoreside.moos, else its first targ_*.moos or *.moos)
  --no_isolation          original style: no network namespace per run (then one at a time,
                          as their fixed ports would collide)
  --progress, --no_progress   the progress bar (default: on a terminal)
  --dry_run               print the runs and stop
  -h, --help

Examples:
  pMissionMatrix missions/s1_alpha --runs=8 --jobs=4 --arg=--lockstep
  pMissionMatrix missions/s1_alpha --arg=--lockstep --vary="--seed={1..4}" --jobs=2
  pMissionMatrix ../m2_berta --arg=10 --vary="--max_spd={1,2}" --finish="DB_UPTIME > 300"

Exit code: 0 when every run passed, 1 when some did not, 2 on a bad command line.
)";

namespace {

bool intValue(const std::string& text, int& out, int min) {
  double d = 0;
  if (!isNumber(text) || !setDoubleOnString(d, text) || d < min || d > 1e6 ||
      d != static_cast<int>(d))
    return false;
  out = static_cast<int>(d);
  return true;
}

// Replaces the first {a..b} or {x,y} in `text` by each of its values, recursively.
void expandBraces(const std::string& text, std::vector<std::string>& out) {
  for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    const size_t close = text.find('}', open);
    if (close == std::string::npos) break;
    const std::string inner = text.substr(open + 1, close - open - 1);
    std::vector<std::string> values;
    const size_t dots = inner.find("..");
    int lo = 0, hi = 0;
    if (dots != std::string::npos && intValue(inner.substr(0, dots), lo, -1000000) &&
        intValue(inner.substr(dots + 2), hi, -1000000)) {
      for (int v = lo; lo <= hi ? v <= hi : v >= hi; v += lo <= hi ? 1 : -1)
        values.push_back(std::to_string(v));
    } else if (inner.find(',') != std::string::npos) {
      values = parseString(inner, ',');
    } else {
      continue;  // {run}, {rep}, or braces that are not ours
    }
    for (const std::string& v : values)
      expandBraces(text.substr(0, open) + v + text.substr(close + 1), out);
    return;
  }
  out.push_back(text);
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

}  // namespace

std::vector<std::string> expandAlternatives(const std::string& spec) {
  std::vector<std::string> out;
  for (const std::string& alt : parseString(spec, '|')) expandBraces(stripBlankEnds(alt), out);
  return out;
}

std::vector<std::string> splitArgs(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& a : parseString(text, ' '))
    if (!stripBlankEnds(a).empty()) out.push_back(stripBlankEnds(a));
  return out;
}

std::optional<MatrixOptions> parseMatrixCommandLine(const std::vector<std::string>& args,
                                                    std::string& error, bool& help) {
  MatrixOptions o;
  help = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    auto opt = [&](const char* name) {
      const std::string prefix = std::string(name) + "=";
      if (!strBegins(a, prefix)) return false;
      value = a.substr(prefix.size());
      return true;
    };
    auto next = [&](const char* name) {  // "-n 8", "-j 4"
      if (a != name || i + 1 >= args.size()) return false;
      value = args[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      help = true;
      return o;
    } else if (opt("--runs") || next("-n")) {
      if (!intValue(value, o.runs, 1))
        return error = "bad --runs value \"" + value + "\"", std::nullopt;
    } else if (opt("--jobs") || next("-j")) {
      if (!intValue(value, o.jobs, 1))
        return error = "bad --jobs value \"" + value + "\"", std::nullopt;
    } else if (opt("--arg")) {
      o.args.push_back(value);
    } else if (opt("--vary")) {
      o.dims.push_back(expandAlternatives(value));
    } else if (opt("--out")) {
      o.out = value;
    } else if (opt("--timeout")) {
      if (!setDoubleOnString(o.timeout, value) || o.timeout <= 0)
        return error = "bad --timeout value \"" + value + "\"", std::nullopt;
    } else if (opt("--var")) {
      o.vars.push_back(value);
    } else if (opt("--finish")) {
      o.finish = value;
    } else if (opt("--query")) {
      o.query = value;
    } else if (a == "--no_isolation") {
      o.isolate = false;
    } else if (a == "--progress") {
      o.progress = true;
    } else if (a == "--no_progress") {
      o.progress = false;
    } else if (a == "--dry_run") {
      o.dry_run = true;
    } else if (strBegins(a, "-")) {
      return error = "unknown option \"" + a + "\" (see --help)", std::nullopt;
    } else {
      o.missions.push_back(a);
    }
  }
  if (o.missions.empty()) return error = "no mission given (see --help)", std::nullopt;
  return o;
}

std::optional<MatrixMission> inspectMission(const std::string& path, std::string& error) {
  std::error_code ec;
  const fs::path folder = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path launch = folder / "launch.sh";
  if (!fs::is_regular_file(launch, ec)) {
    error = path + ": no launch.sh in it";
    return std::nullopt;
  }
  MatrixMission m;
  m.given = path;
  m.folder = folder.string();
  m.launch = launch.string();
  m.name = folder.filename().string();
  std::ifstream in(launch);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  m.ours = text.find("launch_mission.sh") != std::string::npos;
  return m;
}

std::vector<MatrixRun> planRuns(const std::vector<MatrixMission>& missions,
                                const MatrixOptions& options) {
  // Every combination of the dimensions, as lists of argument strings.
  std::vector<std::vector<std::string>> cells{{}};
  for (const std::vector<std::string>& dim : options.dims) {
    std::vector<std::vector<std::string>> grown;
    for (const auto& cell : cells)
      for (const std::string& alt : dim) {
        auto c = cell;
        c.push_back(alt);
        grown.push_back(c);
      }
    cells = grown;
  }
  std::vector<MatrixRun> out;
  for (size_t m = 0; m < missions.size(); ++m) {
    for (const auto& cell : cells) {
      std::string label;
      for (const std::string& part : cell)
        if (!part.empty()) label += (label.empty() ? "" : " ") + part;
      for (int rep = 1; rep <= options.runs; ++rep) {
        MatrixRun r;
        r.index = static_cast<int>(out.size()) + 1;
        r.rep = rep;
        r.mission = m;
        r.cell = label;
        char name[32];
        std::snprintf(name, sizeof name, "run_%03d", r.index);
        r.dir = (fs::path(options.out) / name).string();
        std::vector<std::string> texts = options.args;
        texts.insert(texts.end(), cell.begin(), cell.end());
        for (std::string t : texts) {
          t = replaceAll(replaceAll(t, "{run}", std::to_string(r.index)), "{rep}",
                         std::to_string(rep));
          for (const std::string& a : splitArgs(t)) r.args.push_back(a);
        }
        out.push_back(std::move(r));
      }
    }
  }
  return out;
}
