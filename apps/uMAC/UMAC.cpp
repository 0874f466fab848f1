#include "UMAC.h"

#include "MACReport.h"
#include "MBUtils.h"
#include "MOOSTime.h"

UMAC::UMAC() {
  SetAppSynopsis(
      "The terminal appcast viewer: the nodes and apps heard from, and any app's appcast, "
      "asked for on demand (APPCAST_REQ) as the refresh mode says.");
  SetMissionFileRequired(false);
  SetLockStepObserver();  // a tool outside the mission: never holds up its clock
  Interface()
      .publishes("APPCAST_REQ", "appcast requests to this community, and to all nodes")
      .publishes("APPCAST_REQ_ALL", "requests to all nodes, for uFldShoreBroker to bridge")
      .publishes("APPCAST_REQ_<NODE>", "requests to one other node, for uFldShoreBroker")
      .subscribes("APPCAST", "the appcasts of every app on every node heard from");
}

bool UMAC::OnStartUp() {
  const AppCommandLine& cl = CommandLine();
  if (cl.flag("paused") || cl.flag("p")) view_.refresh = RefreshMode::Paused;
  if (auto n = cl.value("reports")) {
    unsigned count = 0;
    if (setUIntOnString(count, *n) && count > 0) max_reports_ = count;
  }
  input_ = std::make_unique<ConsoleInput>();
  return true;
}

bool UMAC::OnConnectToServer() {
  Register("APPCAST", 0);
  // The community is known only now (from the mission file or the DB).
  requests_ = std::make_unique<ViewerRequests>(GetMOOSName(), GetCommunityName());
  PostRequests(requests_->startUp());
  return true;
}

void UMAC::PostRequests(const std::vector<RequestPost>& posts) {
  for (const RequestPost& p : posts) Notify(p.var, p.value);
}

bool UMAC::Shows(const AppCast& cast) const {
  if (view_.content != MACContent::AppCast) return view_.content != MACContent::Help;
  return cast.getNodeName() == view_.node && cast.getProcName() == view_.app;
}

bool UMAC::OnNewMail(MOOSMSG_LIST& mail) {
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() != "APPCAST" || !msg.IsString()) continue;
    std::optional<AppCast> cast = AppCast::fromString(msg.GetString());
    if (!cast) continue;
    if (tree_.add(*cast) == AppCastTree::Added::NewNode && requests_)
      PostRequests(requests_->newNode(cast->getNodeName()));
    if (Shows(*cast)) changed_ = true;
  }
  return true;
}

void UMAC::Type(const std::string& keys) {
  for (char c : keys)
    if (keys_.onKey(c)) redraw_now_ = true;
}

bool UMAC::Iterate() {
  ++iteration_;
  Type(input_->readAvailable());
  if (IsConnected() && requests_)
    PostRequests(requests_->periodic(view_.refresh, view_.node, view_.app, MOOSRealTime()));
  const bool due = redraw_now_ || (changed_ && IsConnected() &&
                                   screen_.intervalPassed(kTermReportInterval, MOOSRealTime()));
  if (due) Draw();
  return true;
}

std::string UMAC::Screen() const {
  return macReport(tree_, view_, {GetMOOSName(), iteration_, false});
}

void UMAC::Draw() {
  changed_ = false;
  redraw_now_ = false;
  screen_.write(macReport(tree_, view_, {GetMOOSName(), iteration_, screen_.isTerminal()}),
                MOOSRealTime());
  if (max_reports_ && screen_.written() >= *max_reports_) RequestQuit();
}

void UMAC::PrintHelp(std::ostream& out) const {
  out << "Usage: uMAC [file.moos] [OPTIONS]\n\n"
      << "The terminal appcast viewer: pick a node, then an app, and see its appcast.\n\n"
      << "Options:\n"
      << "  --alias=<ProcessName>\n      Register with this name instead of uMAC_<N>.\n"
      << "  --paused, -p\n      Start in the paused refresh mode (no appcast requests).\n"
      << "  --serverhost=<IPAddress>, --serverport=<PortNumber>\n"
      << "      The MOOSDB to watch when no mission file says (else uMAC asks).\n"
      << "  --reports=N\n      Draw N screens, then exit (for scripts and tests).\n"
      << "  -t\n      Accepted for the original's launch scripts; changes nothing.\n"
      << "  --example, -e\n      Display example MOOS configuration block.\n"
      << "  --help, -h\n      Display this help message.\n"
      << "  --interface, -i\n      Display MOOS publications and subscriptions.\n"
      << "  --version, -v\n      Display the release version.\n\n"
      << "Keys at run time: n nodes, p apps, an ID picks, h help, space/u paused,\n"
      << "e events, r streaming, Ctrl-C quits.\n";
}
