#include "PRealm.h"

#include <algorithm>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "RealmCast.h"
#include "RealmReport.h"
#include "TextTable.h"
#include "ValueText.h"
#include "WatchCast.h"

namespace {

// The DB's own variables, for its channel, beyond those some app names.
const char* const kDBVars[] = {"DB_CLIENTS",   "DB_EVENT", "DB_QOS",
                               "DB_RWSUMMARY", "DB_TIME",  "DB_UPTIME"};

ParamTable::Handler clippedDouble(double& target, double lo, double hi) {
  return [&target, lo, hi](const std::string& v, std::string& why) {
    double d = 0;
    if (!setDoubleOnString(d, v)) return why = "expected a number", false;
    target = std::clamp(d, lo, hi);
    return true;
  };
}

ParamTable::Handler positiveInt(int& target) {
  return [&target](const std::string& v, std::string& why) {
    double d = 0;
    if (!setDoubleOnString(d, v) || d < 1)
      return why = "expected a whole number of at least 1", false;
    target = static_cast<int>(d);
    return true;
  };
}

// "a,b,c" over lines of at most `width` characters, as the original lists known apps.
std::vector<std::string> commaLines(const std::vector<std::string>& items, size_t width) {
  std::vector<std::string> lines(1);
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? "," : "");
    if (!lines.back().empty() && lines.back().size() + item.size() > width) lines.emplace_back();
    lines.back() += item;
  }
  return lines;
}

}  // namespace

PRealm::PRealm() {
  SetAppSynopsis(
      "pRealm keeps a shadow copy of its MOOSDB and answers REALMCAST_REQ with realmcasts "
      "(an app's subscriptions and publications) and watchcasts (chosen variables).");
  SetConfigBlockOptional();  // "no warning generated if a configuration block is not provided"
  DeclareParams();
  Interface()
      .subscribes("DB_RWSUMMARY", "every app's subscriptions and publications")
      .subscribes("REALMCAST_REQ", "client=,duration=,proc= or vars=, and format tags")
      .subscribes("<every variable of DB_RWSUMMARY>", "the shadow copy of the DB")
      .publishes("REALMCAST", "a channel's report, node=..!Q!proc=..!Q!count=..!Q!lines")
      .publishes("REALMCAST_CHANNELS", "node=<community>#channels=<app>,...,")
      .publishes("WATCHCAST", "the latest post of one watched variable");
}

void PRealm::DeclareParams() {
  ParamTable& t = Params();
  t.add("relcast_interval", "double [0.4,15]", "0.8", "real seconds between casts to a client",
        clippedDouble(relcast_interval_, 0.4, 15));
  t.add("summary_interval", "double [1,10]", "5",
        "real seconds before REALMCAST_CHANNELS is posted again unchanged",
        clippedDouble(summary_interval_, 1, 10));
  t.add("wrap_length", "int >= 1", "90", "value line length when a client asks to wrap",
        positiveInt(wrap_length_));
  t.add("trunc_length", "int >= 1", "270", "value length when a client asks to truncate",
        positiveInt(trunc_length_));
  t.add("msg_max_hist", "int >= 1", "10", "messages held per variable (accepted; see docs)",
        positiveInt(msg_max_hist_));
  t.add("msg_max_history", "int >= 1", "10", "same as msg_max_hist", positiveInt(msg_max_hist_));
}

bool PRealm::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  summary_timer_.setInterval(summary_interval_);
  shadow_ = std::make_unique<CommunityShadow>(GetCommunityName());
  return true;
}

bool PRealm::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  // The community may be known only from the DB.
  if (shadow_->community() != GetCommunityName())
    shadow_ = std::make_unique<CommunityShadow>(GetCommunityName());
  RegisterVariables();
  return true;
}

void PRealm::RegisterVariables() {
  Register("REALMCAST_REQ", 0);
  for (const char* v : kDBVars) Register(v, 0);
}

bool PRealm::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "REALMCAST_REQ") {
      if (msg.IsString()) OnRequest(msg.GetString());
      continue;
    }
    shadow_->onMail(msg);
    clients_.noteMail(key);
    if (key == "DB_RWSUMMARY" && msg.IsString())
      for (const std::string& v : shadow_->applyRWSummary(msg.GetString()).new_vars) Register(v, 0);
  }
  return true;
}

void PRealm::OnRequest(const std::string& text) {
  auto request = RealmCastRequest::parse(text);
  if (!request) {
    reportRunWarning("Bad REALMCAST_REQ: " + text);
    return;
  }
  if (clients_.add(*request, MOOSPacingTime()))
    reportEvent("Client " + request->client + ", new pipe: " + request->content());
}

std::vector<std::string> PRealm::Channels() const {
  std::vector<std::string> out;
  for (const std::string& app : shadow_->knownApps())
    if (isRealmChannel(app)) out.push_back(app);
  return out;
}

void PRealm::PostChannels() {
  const std::string value = channelsValue(shadow_->community(), Channels());
  const double now = MOOSPacingTime();
  if (!summary_timer_.due(value, now)) return;
  if (Notify("REALMCAST_CHANNELS", value)) summary_timer_.posted(value, now);
}

void PRealm::PostCasts() {
  const double now = MOOSPacingTime();
  const double local = MOOSTime() - m_start_time;
  RealmReportOptions options;
  options.wrap_length = static_cast<size_t>(wrap_length_);
  options.trunc_length = static_cast<size_t>(trunc_length_);
  options.start_time = m_start_time;
  for (const RealmCastRequest& r : clients_.dueRealmCasts(now, relcast_interval_)) {
    options.format = r.format;
    RealmCast cast;
    cast.node = shadow_->community();
    cast.proc = r.proc;
    cast.count = ++cast_counts_[r.proc];
    cast.lines = realmReportLines(*shadow_, r.proc, cast.count, options);
    Notify("REALMCAST", cast.serialize());
    clients_.noteCast(r.client, r.content(), false, local);
  }
  for (const RealmClients::WatchDue& w : clients_.dueWatchCasts(now, relcast_interval_)) {
    const CMOOSMsg* msg = shadow_->latest(w.var);
    if (!msg) continue;  // never written: the first post will be cast
    WatchCast cast{shadow_->community(), w.var,
                   msg->GetSource(),     msg->GetCommunity(),
                   msg->GetTime(),       msg->IsString() ? msg->GetString() : valueText(*msg)};
    Notify("WATCHCAST", cast.serialize());
    clients_.noteCast(w.client, w.content, true, local);
  }
}

bool PRealm::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (IsConnected()) {
    PostChannels();
    PostCasts();
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

// The layout of the original's appcast (its Alpha log, and Listing 68.32).
bool PRealm::buildReport() {
  const std::string rule(44, '-');
  m_msgs << "Configuration: \n"
         << rule << "\n"
         << "  RelCast Interval: " << doubleToString(relcast_interval_, 2) << "\n"
         << "  Summary Interval: " << doubleToString(summary_interval_, 2) << "\n"
         << "  Wrap Length:  " << wrap_length_ << "\n"
         << "  Trunc Length: " << trunc_length_ << "\n"
         << "  Max Msg Hist: " << msg_max_hist_ << "\n\n";

  const std::vector<std::string> apps = shadow_->knownApps();
  m_msgs << "MOOS Community State: \n"
         << rule << "\n"
         << "  MOOSDB Name: " << shadow_->dbName() << "\n"
         << "   Known Apps: " << apps.size() << "\n";
  const std::vector<std::string> lines = commaLines(apps, 45);
  for (size_t i = 0; i < lines.size(); ++i)
    m_msgs << (i == 0 ? "   Known Apps: " : std::string(15, ' ')) << lines[i] << "\n";
  m_msgs << "  Total SVars: " << shadow_->subscribedVarCount() << "\n"
         << "  Total PVars: " << shadow_->publishedVarCount() << "\n"
         << "  Unique Vars: " << shadow_->uniqueVarCount() << "\n"
         << "  UTC Time:    " << doubleToString(MOOSTime(), 2) << "\n"
         << "  Local Time:  " << doubleToString(MOOSTime() - m_start_time, 2) << "\n"
         << "  Summaries:   " << summary_timer_.count() << "\n\n";

  m_msgs << "Recent RealmCasts or WatchCasts:\n"
         << rule << "\n"
         << "  Total RealmCasts: " << clients_.realmCastCount() << "\n"
         << "  Total WatchCasts: " << clients_.watchCastCount() << "\n"
         << rule << "\n";
  TextTable runs({"Count", "Time", "Client", "Content"});
  for (const RealmClients::Run& r : clients_.recentRuns())
    runs.addRow(
        {"(" + std::to_string(r.count) + ")", doubleToString(r.time, 2), r.client, r.content});
  m_msgs << runs.render() << (runs.rowCount() ? "\n" : "");

  m_msgs << "Currently Active Clients:\n" << rule << "\n";
  TextTable active({"Client", "Active", "Content"});
  for (const RealmClients::Active& a : clients_.active(MOOSPacingTime()))
    active.addRow({a.client, doubleToString(a.remaining, 2), a.content});
  m_msgs << active.render();
  return true;
}
