#include "ResultTable.h"

#include <algorithm>
#include <cstdio>

#include "MBUtils.h"

namespace {

std::string seconds(const std::optional<double>& s) {
  if (!s) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", *s);
  return buf;
}

}  // namespace

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void ResultTable::add(MatrixRow row) {
  rows_.push_back(std::move(row));
  std::sort(rows_.begin(), rows_.end(),
            [](const MatrixRow& a, const MatrixRow& b) { return a.run.index < b.run.index; });
}

std::vector<std::string> ResultTable::reportKeys() const {
  std::vector<std::string> keys;
  for (const MatrixRow& r : rows_)
    for (const auto& [k, v] : r.outcome.report)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

std::vector<std::string> ResultTable::varNames() const {
  std::vector<std::string> names = kMatrixResultVars;
  for (const std::string& v : vars_)
    if (std::find(names.begin(), names.end(), v) == names.end()) names.push_back(v);
  return names;
}

std::vector<std::string> ResultTable::header() const {
  std::vector<std::string> h{"run",   "mission", "args", "rep",   "status",
                             "grade", "finish",  "exit", "sim_s", "wall_s"};
  for (const std::string& k : reportKeys()) h.push_back("report:" + k);
  for (const std::string& v : varNames()) h.push_back(v);
  h.push_back("dir");
  return h;
}

std::vector<std::string> ResultTable::cells(const MatrixRow& r) const {
  const RunOutcome& o = r.outcome;
  std::string args;
  for (const std::string& a : r.run.args) args += (args.empty() ? "" : " ") + a;
  std::vector<std::string> c{std::to_string(r.run.index),
                             r.mission,
                             args,
                             std::to_string(r.run.rep),
                             o.status,
                             o.grade,
                             o.finish,
                             std::to_string(o.exit_code),
                             seconds(o.sim_time),
                             seconds(o.wall_time)};
  for (const std::string& k : reportKeys()) {
    std::string value;
    for (const auto& [key, v] : o.report)
      if (key == k) value = v;
    c.push_back(value);
  }
  for (const std::string& v : varNames()) c.push_back(o.vars.count(v) ? o.vars.at(v) : "");
  c.push_back(r.run.dir);
  return c;
}

std::string ResultTable::csv() const {
  std::string out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csvField(fields[i]);
    out += "\n";
  };
  line(header());
  for (const MatrixRow& r : rows_) line(cells(r));
  return out;
}

std::string ResultTable::summary(double elapsed) const {
  std::vector<std::vector<std::string>> table{header()};
  table.back().pop_back();  // the folder: in the CSV only
  for (const MatrixRow& r : rows_) {
    table.push_back(cells(r));
    table.back().pop_back();
  }
  std::vector<size_t> width(table.front().size(), 0);
  for (const auto& row : table)
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  std::string out;
  for (const auto& row : table) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      std::string cell = row[i];
      cell.resize(width[i], ' ');
      line += (i ? "  " : "") + cell;
    }
    out += stripBlankEnds(line) + "\n";
  }
  int pass = 0, finished = 0, fail = 0, timeout = 0, error = 0;
  double wall = 0;
  for (const MatrixRow& r : rows_) {
    const std::string& s = r.outcome.status;
    pass += s == "pass";
    finished += s == "finished";
    fail += s == "fail";
    timeout += s == "timeout";
    error += s == "error";
    wall += r.outcome.wall_time;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "\n%zu runs: %d pass, %d finished ungraded, %d fail, %d timeout, %d error\n"
                "%.1f s in all, %d at a time; the runs' own wall times add up to %.1f s\n"
                "%.2f missions per minute\n",
                rows_.size(), pass, finished, fail, timeout, error, elapsed, jobs_, wall,
                elapsed > 0 ? 60.0 * static_cast<double>(rows_.size()) / elapsed : 0.0);
  return out + buf;
}

bool ResultTable::allPassed() const {
  return std::all_of(rows_.begin(), rows_.end(), [](const MatrixRow& r) {
    return r.outcome.status == "pass" || r.outcome.status == "finished";
  });
}
