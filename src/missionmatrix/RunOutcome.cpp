#include "RunOutcome.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "AlogReader.h"
#include "MBUtils.h"

namespace fs = std::filesystem;

const std::vector<std::string> kMatrixResultVars = {"MISSION_RESULT", "MISSION_EVALUATED"};

namespace {

std::string lastLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!stripBlankEnds(line).empty()) last = line;
  return last;
}

std::string tokenOf(const std::string& line, const std::string& key) {
  for (const auto& [k, v] : reportColumns(line))
    if (k == key) return v;
  return "";
}

// The report file pMissionEval appended to (results.txt by our missions' convention, or
// whatever its report_file names), searched in the run's folder and below.
std::string reportLine(const std::string& run_dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run_dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file() || it->path().filename() != "results.txt") continue;
    std::ifstream in(it->path());
    std::stringstream text;
    text << in.rdbuf();
    return lastLine(text.str());
  }
  return "";
}

void readLogs(const std::string& run_dir, const std::vector<std::string>& vars, RunOutcome& out) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run_dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file() || !(strEnds(name, ".alog") || strEnds(name, ".alog.gz"))) continue;
    AlogReader reader;
    if (!reader.open(it->path().string())) continue;
    AlogEntry e;
    double last = 0;
    bool any = false;
    while (reader.nextEntry(e)) {
      last = std::max(last, e.timestamp);
      any = true;
      if (std::find(vars.begin(), vars.end(), e.var) != vars.end())
        out.vars[std::string(e.var)] = std::string(trimmedValue(e));
    }
    if (any && (!out.sim_time || last > *out.sim_time)) out.sim_time = last;
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> reportColumns(const std::string& line) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    std::string value = token;
    const std::string key = biteString(value, '=');
    if (!key.empty() && token.find('=') != std::string::npos) out.emplace_back(key, value);
  }
  return out;
}

RunOutcome readOutcome(const std::string& run_dir, const std::string& output, int exit_code,
                       bool timed_out, double wall_time,
                       const std::vector<std::string>& more_vars) {
  RunOutcome o;
  o.exit_code = exit_code;
  o.wall_time = wall_time;
  const std::string last = lastLine(output);
  o.finish = tokenOf(last, "finish");
  std::vector<std::string> vars = kMatrixResultVars;
  for (const std::string& v : more_vars)
    if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
  readLogs(run_dir, vars, o);
  const std::string report = reportLine(run_dir);
  o.report = reportColumns(report);
  // The grade: what the launch said (ours), else the report file's, else the log's.
  std::string grade = tokenOf(last, "grade");
  if (grade.empty() || grade == "none") grade = tokenOf(report, "grade");
  if ((grade.empty() || grade == "none") && o.vars.count("MISSION_RESULT"))
    grade = tolower(o.vars["MISSION_RESULT"]);
  o.grade = grade == "pass" || grade == "fail" ? grade : "none";
  if (timed_out) {
    o.status = "timeout";
    o.note = "stopped after the matrix's --timeout";
  } else if (o.grade != "none") {
    o.status = o.grade;
  } else if (o.finish == "evaluated" || o.finish == "finished") {
    o.status = "finished";  // ended as it should, with nothing that grades it
  } else {
    // Not graded and not finished (its own time limit, a launch that failed): failed, not
    // missing from the table.
    o.status = "fail";
  }
  return o;
}
