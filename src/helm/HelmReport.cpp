#include "HelmReport.h"

#include <algorithm>

#include "MBUtils.h"

namespace {

std::string padded(const std::string& text, size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

// Long values keep their start and end around "..", 55 characters in all, as the original.
std::string shortened(const std::string& value) {
  const size_t max = 55;
  if (value.size() <= max) return value;
  return value.substr(0, 27) + ".." + value.substr(value.size() - 26);
}

std::string elapsed(const HelmStatus& s, const BehaviorStatus& b) {
  return doubleToString(s.time - b.entered, 2);
}

// "name[12.50], other[3.00]" on one line, the original's form for idle behaviors.
std::string concise(const HelmStatus& s, const std::vector<BehaviorStatus>& list) {
  std::string out;
  for (const BehaviorStatus& b : list)
    out += (out.empty() ? "" : ", ") + b.name + "[" + elapsed(s, b) + "]";
  return out;
}

void addPostsTable(const HelmStatus& s, std::vector<std::string>& lines) {
  const std::vector<std::string> header = {"Variable", "Behavior", "Time", "Iter", "Value"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& [var, post] : s.posts)
    rows.push_back({var, post.behavior, doubleToString(post.time, 2), uintToString(post.iteration),
                    shortened(post.value)});
  std::vector<size_t> width;
  for (const std::string& h : header) width.push_back(h.size());
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (size_t c = 0; c + 1 < cells.size(); ++c) out += padded(cells[c], width[c]) + "  ";
    return out + cells.back();
  };
  lines.push_back(line(header));
  std::vector<std::string> dashes;
  for (size_t w : width) dashes.push_back(std::string(w, '-'));
  lines.push_back(line(dashes));
  for (const auto& row : rows) lines.push_back(line(row));
}

}  // namespace

std::vector<std::string> helmReportLines(const HelmStatus& s, bool malconfig) {
  if (malconfig) {
    const std::string bang(49, '!'), blank = "!!" + std::string(45, ' ') + "!!";
    return {bang,
            blank,
            "!!  The helm is in the MALCONFIG state due to  !!",
            "!!  unresolved configuration warnings.         !!",
            blank,
            bang};
  }
  std::vector<std::string> lines;
  std::string modes;
  for (const auto& [var, value] : s.modes) modes += (modes.empty() ? "" : ", ") + value;
  auto timing = [](const char* label, double t, double max) {
    return std::string(label) + doubleToString(t, 2) + "   (max=" + doubleToString(max, 2) + ")";
  };
  lines.push_back("  Comms Policy: open");
  lines.push_back("  Helm Iteration:  " + uintToString(s.iteration));
  lines.push_back("  IvP Functions:   " + intToString(s.ofnum));
  lines.push_back("  Pieces (Formed): " + intToString(s.pieces_formed));
  lines.push_back("  Pieces (Cached): " + intToString(s.pieces_cached));
  lines.push_back("  Mode(s):         " + modes);
  lines.push_back(timing("  SolveTime:   ", s.solve_time, s.max_solve_time));
  lines.push_back(timing("  CreateTime:  ", s.create_time, s.max_create_time));
  lines.push_back(timing("  LoopTime:    ", s.loop_time, s.max_loop_time));
  lines.push_back("  Halted:         " + boolToString(s.halted) + "   (" + intToString(s.warnings) +
                  " warnings)");
  lines.push_back("  Active Goal:    " + boolToString(s.ofnum > 0));

  // The decision space once the helm has iterated; "[]" before.
  std::string space;
  for (unsigned int i = 0; s.iteration > 0 && i < s.domain.size(); ++i)
    space += (space.empty() ? "" : " ") + std::string("[") + s.domain.getVarName(i) + "," +
             doubleToStringX(s.domain.getVarLow(i), 5) + "," +
             doubleToStringX(s.domain.getVarHigh(i), 5) + "," +
             uintToString(s.domain.getVarPoints(i)) + "]";
  lines.push_back("Helm Decision: " + (space.empty() ? std::string("[]") : space));
  for (const auto& [var, value] : s.decision)
    lines.push_back("  " + var + " = " + doubleToStringX(value, 5));

  lines.push_back("Behaviors Spawnable: --------- (" + intToString(s.spawnable.size()) + ")");
  if (!s.spawnable.empty()) {
    std::string names;
    for (const auto& n : s.spawnable) names += (names.empty() ? "" : ", ") + n;
    lines.push_back("  " + names);
  }
  lines.push_back("Behaviors Active: ---------- (" + intToString(s.active.size()) + ")");
  for (const BehaviorStatus& b : s.active)
    lines.push_back("  " + b.name + " [" + elapsed(s, b) + "] (pwt=" + doubleToStringX(b.pwt, 5) +
                    ") (pcs=" + intToString(b.pieces) + ") (cpu=" +
                    doubleToString(s.total_create_time, 2) + ") (upd=" + b.updates + ")");
  lines.push_back("Behaviors Running: --------- (" + intToString(s.running.size()) + ")");
  for (const BehaviorStatus& b : s.running)
    lines.push_back("  " + b.name + " [" + elapsed(s, b) + "] (upd=" + b.updates + ")");
  lines.push_back("Behaviors Disabled: --------- (" + intToString(s.disabled.size()) + ")");
  if (!s.disabled.empty()) lines.push_back("  " + concise(s, s.disabled));
  lines.push_back("Behaviors Idle: ------------ (" + intToString(s.idle.size()) + ")");
  lines.push_back("  " + concise(s, s.idle));
  lines.push_back("Behaviors Completed: ------- (" + intToString(s.completed.size()) + ")");
  if (!s.completed.empty()) lines.push_back("  " + concise(s, s.completed));
  lines.push_back("");

  std::string apps;
  for (const auto& a : s.hold_on_apps) apps += (apps.empty() ? "" : ", ") + a;
  lines.push_back("Hold-On-Apps: " + (apps.empty() ? std::string("none") : apps));
  lines.push_back("");
  lines.push_back("");
  addPostsTable(s, lines);
  return lines;
}
