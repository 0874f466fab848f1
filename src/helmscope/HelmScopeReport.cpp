#include "HelmScopeReport.h"

#include <sstream>

#include "HelmReporter.h"
#include "MBUtils.h"
#include "TextTable.h"

namespace {

// Column widths when truncation is on: the names and sources as wide as the guide's
// example shows them ("pMari..iewer"), values to 40 characters.
constexpr size_t kNameWidth = 18, kSourceWidth = 12, kCommunityWidth = 10, kValueWidth = 40;

std::string refreshText(HelmScopeRefresh r) {
  switch (r) {
    case HelmScopeRefresh::Paused:
      return "PAUSED";
    case HelmScopeRefresh::Streaming:
      return "STREAMING";
    case HelmScopeRefresh::Unthrottled:
      return "STREAMING-FAST";
  }
  return "";
}

std::string header(const HelmScope& s, const HelmScopeFrame& f, const std::string& what) {
  return "(" + f.community + ")(" + refreshText(s.refresh()) + ")===== uHelmScope " + what +
         " ===== " + (s.helmState().empty() ? std::string("n/a") : s.helmState()) + " (" +
         std::to_string(s.reportsWritten() + 1) + ")\n";
}

std::string numberText(const std::string& text, int decimals) {
  double d = 0;
  return setDoubleOnString(d, text) ? doubleToStringX(d, decimals) : text;
}

// Seconds in the state: the summary gives the UTC time the behavior entered it (older
// helms gave the seconds themselves).
std::string sinceText(const SummaryBehavior& b, double now_utc) {
  const double secs = b.since > 1e6 ? now_utc - b.since : b.since;
  return "[" + doubleToString(secs < 0 ? 0 : secs, 2) + "]";
}

void behaviorGroup(std::ostringstream& os, const HelmScope& s, const HelmScopeFrame& f,
                   const std::string& group, const std::string& title, bool concise_ok) {
  const std::vector<SummaryBehavior> list = s.summary().behaviors(group);
  os << "  Behaviors " << title << ": ----- (" << list.size() << ")\n";
  if (group == "active") {
    for (const SummaryBehavior& b : list)
      os << "    " << b.name << " " << sinceText(b, f.now_utc) << " (pwt=" << numberText(b.pwt, 2)
         << ") (pcs=" << b.pieces << ") (cpu=" << numberText(b.cpu, 2)
         << ") (upd=" << (b.updates.empty() ? "n/a" : b.updates) << ")\n";
    return;
  }
  if (concise_ok && s.settings().behaviors_concise) {
    std::string line;
    for (const SummaryBehavior& b : list)
      line += (line.empty() ? "" : ", ") + b.name + " " + sinceText(b, f.now_utc);
    if (!line.empty()) os << "    " << line << "\n";
    return;
  }
  for (const SummaryBehavior& b : list)
    os << "    " << b.name << " " << sinceText(b, f.now_utc)
       << (b.updates.empty() ? "" : " (upd=" + b.updates + ")") << "\n";
}

void summarySection(std::ostringstream& os, const HelmScope& s, const HelmScopeFrame& f) {
  const HelmSummaryState& h = s.summary();
  auto timeLine = [&](const char* label, const char* key) {
    os << "    " << label << ": " << doubleToString(h.number(key), 2)
       << " (max=" << doubleToString(s.maxSeen(key), 2) << ")\n";
  };
  os << "  Helm Iteration: " << (h.empty() ? "n/a" : h.field("iter")) << "\n";
  os << "  IvP Functions:  " << (h.field("ofnum").empty() ? "0" : h.field("ofnum")) << "\n";
  std::string modes;
  for (const std::string& m : h.modes()) modes += (modes.empty() ? " " : ", ") + m;
  os << "  Mode(s):" << modes << "\n";
  timeLine("SolveTime", "solve_time");
  timeLine("CreateTime", "create_time");
  timeLine("LoopTime", "loop_time");
  os << "    Halted: " << (h.field("halted").empty() ? "false" : h.field("halted")) << " ("
     << (h.field("warnings").empty() ? "0" : h.field("warnings")) << " warnings)\n";
  const std::string domain = h.field("ivpdomain").empty() ? s.domain() : h.field("ivpdomain");
  os << "  Helm Decision: " << domainText(domain) << "\n";
  for (const auto& [var, value] : h.decision()) os << "    " << var << " = " << value << "\n";
  behaviorGroup(os, s, f, "active", "Active", false);
  behaviorGroup(os, s, f, "running", "Running", false);
  behaviorGroup(os, s, f, "idle", "Idle", true);
  if (!h.behaviors("disabled").empty()) behaviorGroup(os, s, f, "disabled", "Disabled", true);
  behaviorGroup(os, s, f, "completed", "Completed", true);
}

void scopeSection(std::ostringstream& os, const HelmScope& s) {
  const bool trunc = s.settings().truncated_output;
  os << "\n\n# MOOSDB-SCOPE ----- (Hit '#' to en/disable)\n#\n";
  TextTable t({"VarName", "Source", "Time", "Commty", "VarValue"});
  for (const std::string& var : s.scopeVars()) {
    const HelmScope::ScopeEntry& e = s.scope().at(var);
    const bool virgin = e.time < 0;
    if (virgin && !s.settings().display_virgins) continue;
    auto cut = [&](const std::string& text, size_t w) {
      return trunc ? truncateMiddle(text, w) : text;
    };
    t.addRow({cut(var, kNameWidth), virgin ? "n/a" : cut(e.source, kSourceWidth),
              virgin ? "n/a" : doubleToString(e.time, 2),
              virgin ? "n/a" : cut(e.community, kCommunityWidth),
              virgin ? "" : (trunc ? truncateEnd(e.value, kValueWidth) : e.value)});
  }
  os << t.render("# ");
}

void postsSection(std::ostringstream& os, const HelmScope& s) {
  const bool trunc = s.settings().truncated_output;
  os << "\n\n@ BEHAVIOR-POSTS TO MOOSDB ----- (Hit '@' to en/disable)\n@\n";
  TextTable t({"MOOS Var", "Behavior", "Iter", "Value"});
  std::string last_behavior;
  for (const auto& [key, post] : s.behaviorPosts()) {
    const auto& [behavior, var] = key;
    if (!last_behavior.empty() && behavior != last_behavior) t.addRow({"-----"});
    last_behavior = behavior;
    t.addRow({var, behavior, std::to_string(post.iteration),
              trunc ? truncateMiddle(post.value, kValueWidth) : post.value});
  }
  os << t.render("@ ");
}

std::string warningsScreen(const HelmScope& s, const HelmScopeFrame& f) {
  std::ostringstream os;
  os << header(s, f, "Behavior Warnings");
  os << "  Warnings: " << s.warnings().size() << " (most recent first)\n";
  for (auto it = s.warnings().rbegin(); it != s.warnings().rend(); ++it)
    os << "  [" << doubleToString(it->first, 2) << "] " << it->second << "\n";
  return os.str();
}

std::string lifeScreen(const HelmScope& s, const HelmScopeFrame& f) {
  std::ostringstream os;
  os << header(s, f, "Life Events");
  TextTable t({"Time", "Iter", "Event", "Behavior", "Behavior Type", "Spawning Seed"});
  for (const std::string& v : s.lifeEvents()) {
    LifeEvent e;
    if (parseLifeEvent(v, e)) t.addRow({e.time, e.iter, e.event, e.behavior, e.type, e.seed});
  }
  os << t.render("  ");
  return os.str();
}

// IVPHELM_MODESET "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING" as a tree,
// the helm's present modes marked.
std::string modesScreen(const HelmScope& s, const HelmScopeFrame& f) {
  std::ostringstream os;
  os << header(s, f, "Hierarchical Modes");
  std::vector<std::pair<std::string, std::string>> decl;  // parent, value
  for (const std::string& d : parseString(s.modeSet(), '#')) {
    const size_t comma = d.find(',');
    if (comma == std::string::npos) continue;
    decl.emplace_back(stripBlankEnds(d.substr(0, comma)), stripBlankEnds(d.substr(comma + 1)));
  }
  std::string current;
  for (const std::string& m : s.summary().modes()) current += "@" + m.substr(m.find('@') + 1);
  // A mode path a:b is current when some mode variable's value starts with it.
  auto print = [&](auto& self, const std::string& parent, const std::string& path,
                   int depth) -> void {
    for (const auto& [p, value] : decl) {
      if (p != parent) continue;
      const std::string here = path.empty() ? value : path + ":" + value;
      const bool on = current.find("@" + here) != std::string::npos;
      os << std::string(2 + 2 * depth, ' ') << value << (on ? "  <==" : "") << "\n";
      self(self, here, here, depth + 1);
    }
  };
  if (decl.empty()) os << "  No hierarchical modes declared (IVPHELM_MODESET).\n";
  print(print, "---", "", 0);
  return os.str();
}

}  // namespace

std::string truncateMiddle(const std::string& text, size_t width) {
  if (text.size() <= width || width < 4) return text;
  const size_t head = (width - 2) / 2, tail = width - 2 - head;
  return text.substr(0, head) + ".." + text.substr(text.size() - tail);
}

std::string truncateEnd(const std::string& text, size_t width) {
  if (text.size() <= width || width < 2) return text;
  return text.substr(0, width - 1) + "+";
}

std::string helmScopeHelp() {
  return "KeyStroke  Function\n"
         "---------  ---------------------------\n"
         "Getting Help:\n"
         "    h      Show this Help msg - 'r' to resume\n"
         "\n"
         "Modifying the Refresh Mode:\n"
         "    Spc    Refresh Mode: Pause (after updating once)\n"
         "    r      Refresh Mode: Streaming (throttled)\n"
         "    R      Refresh Mode: Streaming (unthrottled)\n"
         "\n"
         "Modifying the Content Mode:\n"
         "    d      Content Mode: Show normal reporting (default)\n"
         "    w      Content Mode: Show behavior warnings\n"
         "    l      Content Mode: Show life events\n"
         "    m      Content Mode: Show hierarchical mode structure\n"
         "\n"
         "Modifying the Content Format or Filtering:\n"
         "    b      Toggle Show Idle/Completed Behavior Details\n"
         "    '      Toggle truncation of column output (also t)\n"
         "    v      Toggle display of virgins in MOOSDB-Scope output (also g)\n"
         "    #      Toggle Show the MOOSDB-Scope Report\n"
         "    @      Toggle Show the Behavior-Posts Report (also o)\n"
         "\n"
         "Hit 'r' to resume outputs, or SPACEBAR for a single update\n";
}

std::string helmScopeReport(const HelmScope& s, const HelmScopeFrame& f) {
  switch (s.content()) {
    case HelmScopeContent::Help:
      return helmScopeHelp();
    case HelmScopeContent::Warnings:
      return warningsScreen(s, f);
    case HelmScopeContent::LifeEvents:
      return lifeScreen(s, f);
    case HelmScopeContent::Modes:
      return modesScreen(s, f);
    case HelmScopeContent::Normal:
      break;
  }
  std::ostringstream os;
  os << header(s, f, "Report");
  summarySection(os, s, f);
  if (s.settings().display_moos_scope) scopeSection(os, s);
  if (s.settings().display_bhv_posts) postsSection(os, s);
  return os.str();
}
