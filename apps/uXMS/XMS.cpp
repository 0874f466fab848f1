#include "XMS.h"

#include <iostream>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "ScopeReport.h"

namespace {

ParamTable::Handler boolInto(bool& target) {
  return [&target](const std::string& v, std::string& why) {
    if (setBooleanOnString(target, v)) return true;
    why = "expected true or false";
    return false;
  };
}

}  // namespace

XMS::XMS(XMSCommandLine command_line) : cl_(std::move(command_line)) {
  SetMissionFileRequired(false);
  SetConfigBlockOptional();  // scoping a community needs no uXMS block
  SetLockStepObserver();     // a tool outside the mission: never holds up its clock
  SetAppSynopsis("A terminal scope on the MOOSDB: variables, their history and the processes.");
  DeclareParams();
  Interface()
      .subscribes("DB_CLIENTS", "the processes shown in the processes mode")
      .subscribes("DB_UPTIME", "the MOOSDB's start time; report times are relative to it")
      .subscribes("PROC_WATCH_SUMMARY", "shown in the processes mode (from uProcessWatch)")
      .subscribes("USER-DEFINED", "the scope list: var and source parameters, arguments");
}

void XMS::DeclareParams() {
  ScopeSettings& c = config_;
  ParamTable& t = Params();
  t.add(
      "var", "string list", "", "MOOS variables to scope on (several lines allowed)",
      [&c](const std::string& v, std::string&) {
        c.addVars(v);
        return true;
      },
      true);
  t.add(
      "source", "string list", "", "apps whose every variable is scoped on",
      [&c](const std::string& v, std::string&) {
        c.addSources(v);
        return true;
      },
      true);
  t.add(
      "history_var", "string", "", "the variable of the history mode (last line wins)",
      [&c](const std::string& v, std::string&) {
        c.history_var = stripBlankEnds(v);
        return true;
      },
      true);
  t.add("display_virgins", "bool", "true", "show variables never written (as n/a)",
        boolInto(c.display_virgins));
  t.add("display_empty_strings", "bool", "true", "show variables holding an empty string",
        boolInto(c.display_empty_strings));
  t.add("display_source", "bool", "false", "render the Source column", boolInto(c.display_source));
  t.add("display_aux_source", "bool", "false", "show a non-empty aux source instead of source",
        boolInto(c.display_aux_source));
  t.add("display_time", "bool", "false", "render the Time column", boolInto(c.display_time));
  t.add("display_community", "bool", "false", "render the Community column",
        boolInto(c.display_community));
  t.add("display_all", "bool", "false", "scope on every variable in the MOOSDB",
        boolInto(c.display_all));
  t.add("display_history_var", "bool", "true", "show the variable name in the history mode",
        boolInto(c.display_history_var));
  t.add("trunc_data", "int 0|[10,1000] or bool", "0",
        "truncate string values to N characters (0 or false: no; true: 40)",
        [&c](const std::string& v, std::string& why) {
          if (c.setTruncation(v)) return true;
          why = "expected true, false, 0 or a length in [10,1000]";
          return false;
        });
  t.add("wrap_data", "bool", "false", "wrap long string values over several lines",
        boolInto(c.wrap));
  t.add("wrap_data_len", "int [10,120]", "45", "line length when wrapping values",
        [&c](const std::string& v, std::string& why) {
          unsigned n = 0;
          if (setUIntOnString(n, v) && n >= ScopeSettings::kMinWrapLen &&
              n <= ScopeSettings::kMaxWrapLen) {
            c.wrap_len = n;
            return true;
          }
          why = "expected a length in [10,120]";
          return false;
        });
  t.add("term_report_interval", c.term_report_interval, 0, 10,
        "minimum real seconds between reports");
  auto color = [&c](const std::string& v, std::string& why) {
    if (c.colors.add(v)) return true;
    why = "expected <variable or app>, <red|green|blue|cyan|magenta>";
    return false;
  };
  t.add("colormap", "var-or-app, color", "", "draw lines of that variable or app in a color", color,
        true);
  t.add("color_map", "var-or-app, color", "", "same as colormap", color, true);
  t.add("refresh_mode", "events|streaming|paused", "events", "when reports are written",
        [&c](const std::string& v, std::string& why) {
          if (auto m = refreshModeFromString(v)) {
            c.refresh_mode = *m;
            return true;
          }
          why = "expected events, streaming or paused";
          return false;
        });
  t.add("content_mode", "scoping|history|procs|help", "scoping", "what reports show",
        [&c](const std::string& v, std::string& why) {
          if (auto m = contentModeFromString(v)) {
            c.content_mode = *m;
            return true;
          }
          why = "expected scoping, history, procs or help";
          return false;
        });
}

bool XMS::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  std::string term;
  print_reports_ = !(m_MissionReader.GetValue("TERM_REPORTING", term) && MOOSStrCmp(term, "false"));
  ScopeSettings settings = config_;
  cl_.apply(settings);
  scope_ = std::make_unique<Scope>(settings);
  scope_->setFallbackStartTime(MOOSTime());
  keys_ = std::make_unique<ConsoleKeys>(*scope_);
  input_ = std::make_unique<ConsoleInput>();
  return true;
}

bool XMS::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  SyncSubscriptions();
  awaiting_current_values_ = true;
  return true;
}

void XMS::SyncSubscriptions() {
  if (!scope_ || !IsConnected()) return;
  const std::set<std::string> vars = scope_->wantedVariables();
  const std::set<std::string> sources = scope_->wantedSources();
  const bool all = scope_->wantsAllVariables();

  bool dropped_wildcard = false;
  if (reg_all_ && !all) {
    UnRegister("*", "*");
    dropped_wildcard = true;
  }
  for (const std::string& s : reg_sources_)
    if (!sources.count(s)) {
      UnRegister("*", s);
      dropped_wildcard = true;
    }
  // Undoing a wildcard also drops plain subscriptions to the variables it matched.
  if (dropped_wildcard) reg_vars_.clear();
  for (const std::string& v : reg_vars_)
    if (!vars.count(v)) UnRegister(v);
  for (const std::string& v : vars)
    if (!reg_vars_.count(v)) Register(v, 0);
  for (const std::string& s : sources)
    if (!reg_sources_.count(s)) Register("*", s, 0);
  if (all && !reg_all_) Register("*", "*", 0);
  reg_vars_ = vars;
  reg_sources_ = sources;
  reg_all_ = all;
}

bool XMS::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail)
    if (scope_->onMail(msg, now)) mail_changed_ = true;
  return true;
}

bool XMS::ReportDue() const {
  if (key_redraw_) return true;
  if (!IsConnected()) return false;         // nothing to show yet, and no community for the header
  if (screen_.written() == 0) return true;  // even when paused, the first report shows the scope
  const ScopeSettings& s = scope_->settings();
  if (s.refresh_mode == RefreshMode::Paused) return false;
  if (!screen_.intervalPassed(s.term_report_interval, MOOSRealTime())) return false;
  return s.refresh_mode == RefreshMode::Streaming || mail_changed_;
}

bool XMS::Iterate() {
  AppCastingMOOSApp::Iterate();
  // A key that changes anything shows its effect at once, in any refresh mode; so space and
  // 'u' write one report and stay paused.
  for (char c : input_->readAvailable())
    if (keys_->onKey(c)) key_redraw_ = true;
  SyncSubscriptions();
  if (awaiting_current_values_ && IsConnected()) {
    // The DB answers in order, so once this request is answered the current values of
    // everything just subscribed are in the inbox; they reach OnNewMail before the next
    // Iterate, and the first report shows them instead of a screen of n/a.
    MOOSMSG_LIST answer;
    ServerRequest("VAR_SUMMARY", answer, 2.0);
    awaiting_current_values_ = false;
    return true;
  }
  if (print_reports_ && ReportDue()) WriteReport();
  PostReport("noterm");  // answers appcast requests
  return true;
}

bool XMS::buildReport() {
  m_msgs << scopeReport(*scope_, MOOSTime(), colors_in_report_);
  const std::string prompt = keys_->promptLine();
  if (!prompt.empty()) m_msgs << "\n" << prompt << "\n";
  return true;
}

void XMS::WriteReport() {
  mail_changed_ = false;
  key_redraw_ = false;
  colors_in_report_ = true;
  std::optional<AppCast> cast = MakeAppCast();
  colors_in_report_ = false;
  if (!cast) return;
  screen_.write(cast->getFormattedString(), MOOSRealTime());
  if (cl_.reports && screen_.written() >= *cl_.reports) RequestQuit();
}

void XMS::PrintHelp(std::ostream& out) const {
  out << "Usage: uXMS [file.moos] [OPTIONS] [MOOSVar ...]\n"
      << "Options:\n"
      << "  --alias=<ProcessName>\n      Launch uXMS with the given process name rather than "
         "uXMS.\n"
      << "  --all,-a\n      Show ALL MOOS variables in the MOOSDB\n"
      << "  --clean,-c\n      Ignore scope variables in file.moos\n"
      << "  --colormap=<MOOSVar>,<color>\n"
      << "      Display all entries where the variable, source, or community\n"
      << "      has VAR as substring. Allowable colors: blue, red, magenta,\n"
      << "      cyan, or green.\n"
      << "  --colorany=<MOOSVar>,<MOOSVar>,...\n"
      << "      Display all entries where the variable, community, or source\n"
      << "      has VAR as substring. Color auto-chosen from unused colors.\n"
      << "  --example, -e\n      Display example MOOS configuration block.\n"
      << "  --filter=<pattern>\n      Show only variables with the pattern in their name.\n"
      << "  --help,-h\n      Display this help message.\n"
      << "  --history=<MOOSVar>\n      Allow history-scoping on variable\n"
      << "  --interface,-i\n      Display MOOS publications and subscriptions.\n"
      << "  --mask=virgin,empty\n      Hide never-written variables and/or empty strings.\n"
      << "  --novirgins,-g\n      Don't display virgin variables\n"
      << "  --mode=[paused,EVENTS,streaming]\n"
      << "      Determine display mode. Paused: scope updated only on user\n"
      << "      request. Events: data updated only on change to a scoped\n"
      << "      variable. Streaming: updates continuously on each app-tick.\n"
      << "  --serverhost=<IPAddress>\n  --mooshost=<IPAddress>\n"
      << "      Connect to MOOSDB at IP=value, not from the .moos file.\n"
      << "  --serverport=<PortNumber>\n  --moosport=<PortNumber>\n"
      << "      Connect to MOOSDB at port=value, not from the .moos file.\n"
      << "  --show=[source,time,community,aux]\n"
      << "      Turn on data display in the named column, source, time, or\n"
      << "      community. All off by default enabling aux shows the\n"
      << "      auxilliary source in the souce column.\n"
      << "  --src=<MOOSApp>,<MOOSApp>, ...\n"
      << "      Scope on all vars posted by the given MOOS processes\n"
      << "  --trunc=value [10,1000]\n      Truncate the output in the data column.\n"
      << "  --termint=value [0,10] (default is 0.6)\n"
      << "      Minimum real-time seconds between terminal reports.\n"
      << "  --reports=N\n      Write N reports, then exit (for scripts and tests).\n"
      << "  --version,-v\n      Display the release version of uXMS.\n\n"
      << "Shortcuts\n"
      << "  -t  Short for --trunc=25\n"
      << "  -p  Short for --mode=paused\n"
      << "  -s  Short for --show=source\n"
      << "  -st Short for --show=source,time\n\n"
      << "Without a file.moos or --serverhost/--serverport, uXMS asks for both.\n"
      << "Keys at run time: hit 'h' for the list.\n";
}
