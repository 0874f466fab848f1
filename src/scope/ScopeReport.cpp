#include "ScopeReport.h"

#include <vector>

#include "TextTable.h"
#include "ValueLayout.h"
#include "ValueText.h"

namespace {

std::string modeTag(const ScopeSettings& s) {
  return "(" + contentModeName(s.content_mode) + ":" + refreshModeName(s.refresh_mode) + ")";
}

bool showSource(const ScopeSettings& s) { return s.display_source || s.display_aux_source; }

std::string sourceCell(const CMOOSMsg& msg, const ScopeSettings& s) {
  if (!showSource(s)) return "";
  if (s.display_aux_source && !msg.GetSourceAux().empty()) return "[" + msg.GetSourceAux() + "]";
  return msg.GetSource();
}

// Adds one variable's line(s): wrapping continues the value on lines of its own.
void addValueRows(TextTable& table, std::vector<std::string> cells, const std::string& value,
                  const ScopeSettings& s, const std::string& color) {
  std::vector<std::string> parts =
      s.wrap ? wrapValue(value, s.wrap_len) : std::vector<std::string>{value};
  for (size_t i = 0; i < parts.size(); ++i) {
    std::vector<std::string> row = i == 0 ? cells : std::vector<std::string>(cells.size());
    row.push_back(parts[i]);
    table.addRow(row, color);
  }
}

std::string scopingReport(const Scope& scope, const ColorMap& colors) {
  const ScopeSettings& s = scope.settings();
  TextTable table({"VarName", showSource(s) ? "(S)ource" : "(S)", s.display_time ? "(T)ime" : "(T)",
                   s.display_community ? "(C)ommunity" : "(C)", "VarValue " + modeTag(s)});
  for (const std::string& var : scope.scopingRows()) {
    const CMOOSMsg* msg = scope.latest(var);
    if (!msg) {
      addValueRows(table, {var, "", "", ""}, kVirginText, s, colors.codeFor(var, "", ""));
      continue;
    }
    std::vector<std::string> cells = {
        var, sourceCell(*msg, s),
        s.display_time ? timeText(msg->GetTime() - scope.dbStartTime()) : "",
        s.display_community ? msg->GetCommunity() : ""};
    addValueRows(table, cells, shownValue(*msg, s), s,
                 colors.codeFor(var, msg->GetSource(), msg->GetCommunity()));
  }
  return table.render();
}

std::string historyReport(const Scope& scope, const ColorMap& colors) {
  const ScopeSettings& s = scope.settings();
  if (s.history_var.empty())
    return "No history variable: set one with --history=<MOOSVar> or history_var = <MOOSVar>\n";
  std::vector<std::string> headers;
  if (s.display_history_var) headers.push_back("VarName");
  for (const char* h : {showSource(s) ? "(S)ource" : "(S)", s.display_time ? "(T)ime" : "(T)",
                        s.display_community ? "(C)ommunity" : "(C)"})
    headers.push_back(h);
  headers.push_back("VarValue " + modeTag(s));
  TextTable table(headers);
  const auto& entries = scope.history().entries();
  const size_t first = entries.size() > s.history_lines ? entries.size() - s.history_lines : 0;
  for (size_t i = first; i < entries.size(); ++i) {
    const CMOOSMsg& msg = entries[i].msg;
    std::vector<std::string> cells;
    if (s.display_history_var) cells.push_back(s.history_var);
    cells.push_back(sourceCell(msg, s));
    cells.push_back(s.display_time ? timeText(msg.GetTime() - scope.dbStartTime()) : "");
    cells.push_back(s.display_community ? msg.GetCommunity() : "");
    addValueRows(table, cells, "(" + std::to_string(entries[i].count) + ") " + shownValue(msg, s),
                 s, colors.codeFor(s.history_var, msg.GetSource(), msg.GetCommunity()));
  }
  return table.render();
}

std::string processReport(const Scope& scope, double now) {
  std::string out;
  const bool watcher = [&] {
    for (const auto& p : scope.processes().processes())
      if (p.name.rfind("uProcessWatch", 0) == 0) return true;
    return false;
  }();
  if (scope.procWatchSummary())
    out += "PROC_WATCH_SUMMARY: " + *scope.procWatchSummary() + "\n";
  else
    out += watcher ? "PROC_WATCH_SUMMARY: (not yet received)\n"
                   : "PROC_WATCH_SUMMARY: (uProcessWatch is not running)\n";
  out += "\n";
  TextTable table({"ID", "Process Name", "Mail", "Client"});
  for (const ProcessTable::Process& p : scope.processes().processes()) {
    std::string id(1, p.id);
    if (p.mark == ProcessTable::Mark::Included) id = "+" + id;
    if (p.mark == ProcessTable::Mark::Excluded) id = "-" + id;
    table.addRow({id, p.name, p.mail_time < 0 ? "-" : timeText(now - p.mail_time),
                  timeText(now - p.listed_time)});
  }
  return out + table.render();
}

std::string helpReport() {
  TextTable table({"KeyStroke", "Function", "(HELP)"});
  const char* const keys[][2] = {
      {"s", "Toggle show source of variables"},
      {"t", "Toggle show time of variables"},
      {"c", "Toggle show community of variables"},
      {"v", "Toggle show virgin variables"},
      {"x", "Toggle show Auxilliary Src if non-empty"},
      {"j", "Toggle show variable name in history mode"},
      {"w", "Toggle wrapping of long values"},
      {"d", "Content Mode: Scoping Normal"},
      {"h", "Content Mode: Help. Hit 'R' to resume"},
      {"p", "Content Mode: Processes Info"},
      {"z", "Content Mode: Variable History"},
      {"> or <", "Show More or Less Variable History"},
      {"} or {", "Show More or Less Truncated VarValue"},
      {"/", "Begin entering a filter string"},
      {"'", "Toggle Data Field truncation"},
      {"?", "Clear current filter"},
      {"+ or -", "Include or exclude a process (by ID)"},
      {"a", "Revert to variables shown at startup"},
      {"A", "Display all variables in the database"},
      {"u/SPC", "Refresh Mode: Update then Pause"},
      {"r", "Refresh Mode: Streaming"},
      {"e", "Refresh Mode: Event-driven refresh"},
  };
  for (const auto& k : keys) table.addRow({k[0], k[1]});
  return table.render();
}

}  // namespace

std::string shownValue(const CMOOSMsg& msg, const ScopeSettings& s) {
  if (!msg.IsString()) return valueText(msg);
  const std::string full = printableText(msg.GetString());
  const std::string text = s.trunc ? truncateValue(full, s.trunc_len) : full;
  return "\"" + text + "\"";
}

std::string scopeReport(const Scope& scope, double now, bool with_colors) {
  static const ColorMap kNoColors;
  const ColorMap& colors = with_colors ? scope.settings().colors : kNoColors;
  switch (scope.settings().content_mode) {
    case ContentMode::History:
      return historyReport(scope, colors);
    case ContentMode::Procs:
      return processReport(scope, now);
    case ContentMode::Help:
      return helpReport();
    case ContentMode::Scoping:
      break;
  }
  return scopingReport(scope, colors);
}
