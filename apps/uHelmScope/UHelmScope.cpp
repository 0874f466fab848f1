#include "UHelmScope.h"

#include <algorithm>

#include "HelmScopeReport.h"
#include "MBUtils.h"
#include "MOOSTime.h"

namespace {

ParamTable::Handler boolInto(bool& target) {
  return [&target](const std::string& v, std::string& why) {
    if (setBooleanOnString(target, v)) return true;
    why = "expected true or false";
    return false;
  };
}

}  // namespace

HelmScopeCommandLine HelmScopeCommandLine::parse(const std::vector<std::string>& args) {
  HelmScopeCommandLine cl;
  for (const std::string& a : args) {
    if (a == "--clean" || a == "-c")
      cl.clean = true;
    else if (a == "--noscope" || a == "-x")
      cl.noscope = true;
    else if (a == "--noposts" || a == "-p")
      cl.noposts = true;
    else if (a == "--novirgins" || a == "-g")
      cl.novirgins = true;
    else if (a == "--streaming" || a == "-s")
      cl.streaming = true;
    else if (a == "--trunc" || a == "-t")
      cl.trunc = true;
    else if (a.starts_with("--reports=")) {
      unsigned n = 0;
      if (setUIntOnString(n, a.substr(10)) && n > 0) cl.reports = n;
    } else if (!a.empty() && a[0] != '-' && !strEnds(a, ".moos") && !strEnds(a, ".moos++")) {
      cl.vars.push_back(a);
      continue;
    }
    cl.framework.push_back(a);
  }
  return cl;
}

UHelmScope::UHelmScope(HelmScopeCommandLine cl) : cl_(std::move(cl)) {
  SetMissionFileRequired(false);
  SetConfigBlockOptional();  // "Launching uHelmScope with a MOOS file that does not contain a
                             // uHelmScope configuration block is perfectly reasonable."
  SetAppSynopsis(
      "A console scope on the IvP helm: its summary each iteration (mode, decision, behaviors "
      "by state), a scope on chosen MOOS variables and on the variables the helm's conditions "
      "use, and the helm's behavior posts.");
  // The switches first; the configuration block, read later, takes precedence (47.7).
  settings_.display_moos_scope = !cl_.noscope;
  settings_.display_bhv_posts = !cl_.noposts;
  settings_.display_virgins = !cl_.novirgins;
  settings_.truncated_output = cl_.trunc;
  settings_.paused = !cl_.streaming;
  ParamTable& t = Params();
  t.add("paused", "bool", "true", "start paused (Spc for one update, r to stream)",
        boolInto(settings_.paused));
  t.add("display_moos_scope", "bool", "true", "show the MOOSDB-Scope section ('#')",
        boolInto(settings_.display_moos_scope));
  t.add("display_bhv_posts", "bool", "true", "show the Behavior-Posts section ('@')",
        boolInto(settings_.display_bhv_posts));
  t.add("display_virgins", "bool", "true", "show scoped variables never written ('v')",
        boolInto(settings_.display_virgins));
  t.add("truncated_output", "bool", "false", "truncate the columns of the scope sections (''')",
        boolInto(settings_.truncated_output));
  t.add("tuncated_output", "bool", "false", "same as truncated_output (the guide's spelling)",
        boolInto(settings_.truncated_output));
  t.add("behaviors_concise", "bool", "true", "idle and completed behaviors on one line ('b')",
        boolInto(settings_.behaviors_concise));
  t.add(
      "var", "VAR, VAR, ...", "", "variables to scope on (several lines allowed)",
      [this](const std::string& v, std::string&) {
        config_vars_.push_back(v);
        return true;
      },
      true);
  Interface()
      .publishes("IVPHELM_REJOURNAL", "asks the helm for a complete IVPHELM_SUMMARY, at launch")
      .publishes("APPCAST", "the report, when an appcast viewer asks")
      .subscribes("IVPHELM_SUMMARY, IVPHELM_STATE", "the helm's summary and state")
      .subscribes("IVPHELM_DOMAIN, IVPHELM_MODESET", "its decision space and mode tree")
      .subscribes("IVPHELM_STATEVARS", "the variables of its conditions: scoped too")
      .subscribes("IVPHELM_LIFE_EVENT, BHV_WARNING", "behavior life events, warnings")
      .subscribes("* from pHelmIvP*", "the behavior posts (source-aux <iteration>:<behavior>)")
      .subscribes("<USER-DEFINED>", "the variables of var lines and the command line");
}

void UHelmScope::PrintHelp(std::ostream& out) const {
  out << "===============================================================\n"
      << "Usage: uHelmScope file.moos [OPTIONS] [MOOS Variables]\n"
      << "===============================================================\n\n"
      << "Options:\n"
      << "  --alias=<ProcessName>\n      Launch uHelmScope with the given process name rather\n"
      << "      than uHelmScope_<N>.\n"
      << "  --clean, -c\n      MOOS variables specified in given .moos file are excluded\n"
      << "      from the MOOSDB-Scope output block.\n"
      << "  --example, -e\n      Display example MOOS configuration block.\n"
      << "  --help, -h\n      Display this help message.\n"
      << "  --interface, -i\n      Display MOOS publications and subscriptions.\n"
      << "  --noscope,-x\n      Suppress MOOSDB-Scope output block.\n"
      << "  --noposts,-p\n      Suppress Behavior-Posts output block.\n"
      << "  --novirgins,-g\n      Suppress virgin variables in MOOSDB-Scope output block.\n"
      << "  --streaming,-s\n      Streaming (unpaused) output enabled.\n"
      << "  --trunc,-t\n      Column truncation of scope output is enabled.\n"
      << "  --reports=N\n      Draw N screens, then exit (for scripts and tests).\n"
      << "  --version,-v\n      Display the release version of uHelmScope.\n\n"
      << "MOOS Variables\n  MOOS_VAR1 MOOSVAR_2, ..., MOOSVAR_N\n\n"
      << "Further Notes:\n"
      << "  (1) The order of command line arguments is irrelevant.\n"
      << "  (2) Any MOOS variable used in a behavior run condition or used\n"
      << "      in hierarchical mode declarations will be automatically\n"
      << "      subscribed for in the MOOSDB scope.\n\n"
      << "Keys at run time: h help, Spc one update, r/R streaming, d/w/l/m content,\n"
      << "b t v # @ formats, Ctrl-C quits.\n";
}

void UHelmScope::PrintExample(std::ostream& out) const {
  out << "===============================================================\n"
      << "uHelmScope Example MOOS Configuration\n"
      << "===============================================================\n\n"
      << "ProcessConfig = uHelmScope\n{\n"
      << "  AppTick    = 1      // MOOSApp default is 4\n"
      << "  CommsTick  = 1      // MOOSApp default is 4\n\n"
      << "  paused     = true   // default\n\n"
      << "  display_moos_scope = true    // default\n"
      << "  display_bhv_posts  = true    // default\n"
      << "  display_virgins    = true    // default\n"
      << "  truncated_output   = false   // default\n"
      << "  behaviors_concise  = true    // default\n\n"
      << "  var  = NAV_X, NAV_Y, NAV_SPEED, NAV_DEPTH    // MOOS vars are\n"
      << "  var  = DESIRED_HEADING, DESIRED_SPEED        // case sensitive\n}\n";
}

bool UHelmScope::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  scope_ = std::make_unique<HelmScope>(settings_);
  // -c leaves out the mission file's variables unless the command line names them too.
  if (!cl_.clean)
    for (const std::string& v : config_vars_) scope_->addScopeVars(v);
  for (const std::string& v : cl_.vars) scope_->addScopeVars(v);
  input_ = std::make_unique<ConsoleInput>();
  return true;
}

void UHelmScope::Subscribe() {
  for (const std::string& v : scope_->subscriptions()) {
    if (std::find(registered_.begin(), registered_.end(), v) != registered_.end()) continue;
    Register(v, 0);
    registered_.push_back(v);
  }
}

bool UHelmScope::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registered_.clear();
  Subscribe();
  Register("*", "pHelmIvP*", 0);
  Notify("IVPHELM_REJOURNAL", "true");
  return true;
}

bool UHelmScope::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) scope_->handleMail(msg, GetAppStartTime());
  Subscribe();  // IVPHELM_STATEVARS may have named new variables
  return true;
}

void UHelmScope::Type(const std::string& keys) {
  for (char c : keys)
    if (scope_->onKey(c)) redraw_now_ = true;
}

std::string UHelmScope::Screen() const {
  HelmScopeFrame f{GetCommunityName(), scope_->summary().number("utc_time", MOOSTime())};
  return helmScopeReport(*scope_, f);
}

void UHelmScope::Draw() {
  redraw_now_ = false;
  screen_.write(Screen(), MOOSRealTime());
  scope_->reportDrawn();
  if (cl_.reports && screen_.written() >= *cl_.reports) RequestQuit();
}

bool UHelmScope::Iterate() {
  AppCastingMOOSApp::Iterate();
  Type(input_->readAvailable());
  const double interval = scope_->refresh() == HelmScopeRefresh::Unthrottled ? 0 : kThrottle;
  if (redraw_now_ || (scope_->reportDue() && screen_.intervalPassed(interval, MOOSRealTime())))
    Draw();
  // The screen is ours; the appcast goes only to viewers that ask.
  AppCastingMOOSApp::PostReport("noterm");
  return true;
}

bool UHelmScope::buildReport() {
  m_msgs << Screen();
  return true;
}
