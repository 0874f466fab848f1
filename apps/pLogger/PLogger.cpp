#include "PLogger.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <thread>

#include "MBUtils.h"
#include "MOOSTime.h"

namespace {

constexpr double kDirectoryPostPeriod = 10.0;  // MOOS seconds between LOGGER_DIRECTORY posts
constexpr double kMonitorSilence = 10.0;       // MOOS seconds before a MONITOR warning
// Shutdown without an answer from the DB: mail keeps being taken until the connection has
// been quiet this long (real seconds). The cap also bounds the wait for the DB's answer.
constexpr double kDrainQuietPeriod = 0.15;
constexpr double kDrainMaxPeriod = 2.0;

const char* const kSystemVars[] = {"MOOS_DEBUG", "MOOS_SYSTEM"};

bool isSystemVar(const std::string& key) { return key == "MOOS_DEBUG" || key == "MOOS_SYSTEM"; }

// Booleans as the original reads them: "true" in any case, or a number above zero.
bool parseLoggerBool(const std::string& text, bool& value) {
  const std::string s = tolower(stripBlankEnds(text));
  if (s == "true" || s == "false") {
    value = s == "true";
    return true;
  }
  if (!isNumber(s)) return false;
  value = std::atof(s.c_str()) > 0;
  return true;
}

ParamTable::Handler boolInto(bool& target) {
  return [&target](const std::string& v, std::string& why) {
    if (parseLoggerBool(v, target)) return true;
    why = "expected true or false";
    return false;
  };
}

double realNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

PLogger::PLogger() {
  SetAppSynopsis(
      "pLogger records the community's postings in a stamped log folder: the .alog (one line "
      "per message), .xlog (wildcard exclusions), .ylog (MOOS_DEBUG/MOOS_SYSTEM), .blog "
      "(binary payloads), .slog (synchronous table) and a copy of the mission file.");
  declareParams();
  declareInterface();
}

void PLogger::declareParams() {
  ParamTable& t = Params();
  t.add(
      "Log", "VAR [@ PERIOD] [NOSYNC] [MONITOR]", "",
      "log VAR, asking the DB for at most one posting per PERIOD s (default 2, 0 = all)",
      [this](const std::string& v, std::string& why) {
        auto request = parseLogRequest(v, why);
        if (!request) return false;
        if (!addLogRequest(*request))
          std::cout << "Ignoring request to log " << request->var << " - already requested\n";
        return true;
      },
      true);
  t.add("WildCardLogging", "bool", "false (true without a pLogger block)",
        "log every variable in the MOOSDB (see WildCardPattern/WildCardOmitPattern)",
        boolInto(wildcard_logging_));
  t.add(
      "WildCardPattern", "P1,P2,...", "accept all", "wildcard logging accepts only these",
      [this](const std::string& v, std::string&) {
        wildcards_.addAcceptPatterns(v);
        return true;
      },
      true);
  t.add(
      "WildCardOmitPattern", "P1,P2,...", "MISSION_FILE", "wildcard logging rejects these",
      [this](const std::string& v, std::string&) {
        wildcards_.addOmitPatterns(v);
        return true;
      },
      true);
  t.add("WildCardExclusionLog", "bool", "false",
        "variables rejected by wildcard logging go to the .xlog instead of nowhere",
        boolInto(exclusion_log_));
  t.add("AsyncLog", "bool", "true", "write the .alog (always on with wildcard logging)",
        boolInto(async_log_));
  t.add("SyncLog", "BOOL [@ PERIOD]", "false @ 1.0",
        "write the .slog, one row per PERIOD MOOS seconds (at least 0.1)",
        [this](const std::string& v, std::string& why) {
          std::string text = removeWhite(v);
          const std::string flag = biteString(text, '@');
          if (!parseLoggerBool(flag, sync_log_) || (!text.empty() && !isNumber(text))) {
            why = "expected BOOL [@ PERIOD]";
            return false;
          }
          if (!text.empty()) sync_period_ = std::max(0.1, std::atof(text.c_str()));
          return true;
        });
  t.add("File", file_, "stem of the log folder and file names");
  t.add("PATH", "string", "./",
        "folder the log folder is made in (the global GlobalLogPath wins over it)",
        [this](const std::string& v, std::string&) {
          path_ = v;
          path_given_ = true;
          return true;
        });
  t.add("FileTimeStamp", "bool", "true", "append _<day>_<month>_<year>_____<HH>_<MM>_<SS>",
        boolInto(time_stamp_));
  t.add("UTCLogDirectories", "bool", "false", "stamp names in UTC instead of local time",
        boolInto(utc_directories_));
  t.add("LoggingDirectorySummaryFile", summary_file_,
        "file rewritten at each session start with LastOpenedLoggingDirectory=<folder>");
  t.add("DoublePrecision", double_precision_, "decimals of double values in the .alog");
  t.add("LogAuxSrc", "bool", "false", "append :<aux source> to the source column",
        boolInto(log_aux_src_));
  t.add("MarkExternalCommunityMessages", "bool", "false",
        "append @<community> to the source of mail from another community",
        boolInto(mark_externals_));
  t.add("MarkDataType", "bool", "false", "prefix values with D: or S:", boolInto(mark_data_type_));
  t.add("CompressAlogs", "bool", "false", "write the .alog/.xlog gzipped, as .alog.gz/.xlog.gz",
        boolInto(compress_alogs_));
  t.add("DynamicSyncLogColumns", dynamic_sync_columns_,
        ".slog columns reserved for run-time LOG_REQUESTs (not supported: must be 0)");
}

void PLogger::declareInterface() {
  Interface()
      .subscribes("<APPNAME>_CMD", "COPY_FILE_REQUEST=<file> or LOG_REQUEST=VAR@PERIOD")
      .subscribes("LOGGER_RESTART", "close the files and start a new session")
      .subscribes("MOOS_DEBUG, MOOS_SYSTEM", "always logged, also to the .ylog")
      .subscribes("<Log variables>", "each Log = VAR; everything with WildCardLogging")
      .publishes("LOGGER_DIRECTORY", "the log folder, at start and every 10 s")
      .publishes("MOOS_DEBUG", "notes on restarts, copies and problems");
}

bool PLogger::addLogRequest(const LogRequest& request) {
  if (logged_.count(request.var)) return false;
  logged_.emplace(request.var, Logged{request});
  log_order_.push_back(request.var);
  return true;
}

void PLogger::RequestShutdown() {
  if (shutdown_requests_.fetch_add(1) > 0) RequestQuit();
  // A lock-step logger iterates only when granted a tick, and a stopped clock grants none:
  // it leaves its loop now and drains in OnQuit.
  if (InLockStep()) {
    drain_on_quit_ = true;
    RequestQuit();
  }
}

void PLogger::OnQuit() {
  if (drain_on_quit_ && session_.isOpen()) drainAndQuit();
}

LogSessionOptions PLogger::sessionOptions() const {
  LogSessionOptions o;
  o.stem = file_;
  o.parent = parent_;
  o.time_stamp = time_stamp_;
  o.utc = utc_directories_;
  o.async_log = async_log_;
  o.exclusion_log = wildcard_logging_ && exclusion_log_;
  o.sync_log = sync_log_;
  for (const std::string& var : log_order_)
    if (logged_.at(var).request.sync) o.sync_vars.push_back(var);
  o.mission_file = m_MissionReader.GetFileName();
  if (auto task = m_MissionReader.File().blockValue("pHelm", "TaskFile")) o.hoof_file = *task;
  o.compress = compress_alogs_;
  o.record.log_start = log_start_;
  o.record.double_precision = double_precision_;
  o.record.log_aux_src = log_aux_src_;
  o.record.mark_externals = mark_externals_;
  o.record.community = community_;
  o.record.mark_data_type = mark_data_type_;
  return o;
}

bool PLogger::startSession(std::string& error) {
  // LOGSTART is this process's MOOS time without the skew to the DB, as in the original.
  log_start_ = MOOSLocalTime();
  const std::time_t wall_clock = std::time(nullptr);
  if (!session_.open(sessionOptions(), wall_clock, error)) return false;
  session_wall_clock_ = wall_clock;
  for (const std::string& note : session_.notes())
    std::cerr << GetAppName() << ": " << note << "\n";
  std::cout << "Logging to " << session_.folder() << "\n";
  if (!summary_file_.empty()) {
    std::ofstream summary(summary_file_, std::ios::trunc);
    summary << "LastOpenedLoggingDirectory=" << session_.folder() << "\n";
    if (!summary) std::cerr << GetAppName() << ": could not write " << summary_file_ << "\n";
  }
  Notify("LOGGER_DIRECTORY", session_.folder());
  last_directory_post_ = MOOSTime();
  return true;
}

bool PLogger::OnStartUp() {
  const MissionFile& mission = m_MissionReader.File();
  if (!mission.hasBlock(GetAppName())) wildcard_logging_ = true;
  wildcards_.setExclusionLog(exclusion_log_);
  if (wildcard_logging_) async_log_ = true;
  if (dynamic_sync_columns_ != 0)
    OnConfigWarning("DynamicSyncLogColumns: reserved .slog columns are not supported");

  std::string global_path;
  if (m_MissionReader.GetValue("GlobalLogPath", global_path) && !global_path.empty())
    parent_ = global_path;
  else
    parent_ = path_;
  if (global_path.empty() && !path_given_)
    std::cout << "neither \"::GlobalLogPath\" or \"Path\" are specified\n";

  if (!m_MissionReader.GetValue("Community", community_)) community_ = GetCommunityName();
  for (const char* var : kSystemVars) addLogRequest(LogRequest{var, 0.0, false, false});
  cmd_var_ = toupper(GetAppName()) + "_CMD";

  std::string error;
  if (!startSession(error)) {
    std::cerr << GetAppName() << ": cannot log: " << error << "\n";
    return false;
  }

  // The comms layer keeps subscriptions across reconnects, so registering once is enough.
  for (const std::string& var : log_order_) Register(var, logged_.at(var).request.period);
  Register(cmd_var_, 0);
  Register("LOGGER_RESTART", 0);
  // The DB's own wildcard filter replaces the original's once-a-second VAR_SUMMARY poll:
  // a new variable is logged from its first posting. Explicit Log periods still apply,
  // since a variable's own registration interval beats the filter's.
  if (wildcard_logging_) Register("*", "*", 0);
  const double now = MOOSTime();
  for (auto& [var, logged] : logged_) logged.last_heard = now;
  return true;
}

bool PLogger::OnConnectToServer() {
  if (!GetCommunityName().empty()) community_ = GetCommunityName();
  session_.setCommunity(community_);
  return true;
}

bool PLogger::OnDisconnectFromServer() {
  // The DB keeps no mail for a client that is gone (and cuts off one that reads too slowly).
  std::cerr << GetAppName()
            << ": lost the MOOSDB connection; postings made until it is back are not logged\n";
  return true;
}

bool PLogger::OnNewMail(MOOSMSG_LIST& mail) {
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) handleMessage(msg, now);
  return true;
}

void PLogger::handleMessage(const CMOOSMsg& msg, double now) {
  if (!msg.IsDouble() && !msg.IsString() && !msg.IsBinary()) return;
  const std::string& key = msg.GetKey();
  if (auto it = logged_.find(key); it != logged_.end()) {
    session_.logAsync(msg);
    if (it->second.request.sync) session_.noteSync(msg);
    if (isSystemVar(key) && !msg.IsSkewed(now)) session_.logSystem(msg);
    it->second.last_heard = now;
    it->second.reported_missing = false;
  } else if (wildcard_logging_) {
    bool first = false;
    switch (wildcards_.route(key, &first)) {
      case WildcardRoute::Log:
        if (first) std::cout << "  Added wildcard logging of " << key << "\n";
        session_.logAsync(msg);
        break;
      case WildcardRoute::Exclude:
        if (first) std::cout << "  Added wildcard logging of " << key << "  (xlog)\n";
        session_.logExcluded(msg);
        break;
      case WildcardRoute::Ignore:
        break;
    }
  }
  // Commands delivered at subscription time carry old stamps; only fresh ones count.
  if (!msg.IsString() || msg.IsSkewed(now)) return;
  if (key == cmd_var_) handleCommand(msg);
  if (key == "LOGGER_RESTART") restart_requested_ = true;
}

void PLogger::handleCommand(const CMOOSMsg& msg) {
  std::string command = removeWhite(msg.GetString());
  const std::string verb = biteString(command, '=');
  if (verb == "COPY_FILE_REQUEST") {
    std::string error;
    if (auto dest = session_.copyFile(command, error))
      std::cout << "copied file to " << *dest << "\n";
    else
      Notify("MOOS_DEBUG", GetAppName() + ": " + error);
  } else if (verb == "LOG_REQUEST") {
    std::string why;
    auto request = parseLogRequest(command, why);
    if (!request) {
      Notify("MOOS_DEBUG", GetAppName() + ": bad LOG_REQUEST " + command + ": " + why);
    } else if (addLogRequest(*request)) {
      logged_.at(request->var).last_heard = MOOSTime();
      Register(request->var, request->period);
      std::cout << "Processed dynamic log request on \"" << request->var << "\". (.alog only)\n";
    }
  } else {
    std::cout << "Dynamic command " << msg.GetString() << " is not supported\n";
  }
}

void PLogger::restartSession() {
  restart_requested_ = false;
  const std::string old_folder = session_.folder();
  if (!session_.close()) runWarning("lines were lost closing " + old_folder);
  // A stamped name only changes with the second; opening the same name again would
  // truncate the session just closed.
  while (time_stamp_ && std::time(nullptr) == session_wall_clock_)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  Notify("MOOS_DEBUG", "Closing : " + old_folder);
  std::string error;
  if (!startSession(error)) {
    runWarning("cannot start a new log session: " + error);
    return;
  }
  Notify("MOOS_DEBUG", "Now Logging to : " + session_.folder());
}

bool PLogger::Iterate() {
  if (shutdown_requests_ > 0) {
    drainAndQuit();
    return true;
  }
  const double now = MOOSTime();
  if (restart_requested_) restartSession();
  if (sync_log_) session_.writeSyncRowIfDue(now, sync_period_);
  session_.flush();
  checkWriter();
  checkMonitors(now);
  if (session_.isOpen() && now - last_directory_post_ >= kDirectoryPostPeriod) {
    Notify("LOGGER_DIRECTORY", session_.folder());
    last_directory_post_ = now;
  }
  return true;
}

bool PLogger::takeWaitingMail() {
  MOOSMSG_LIST mail;
  if (!Comms() || !Comms()->Fetch(mail)) return false;
  mail.sort([](const CMOOSMsg& a, const CMOOSMsg& b) { return a.GetTime() < b.GetTime(); });
  OnNewMail(mail);
  return true;
}

void PLogger::drainAndQuit() {
  takeWaitingMail();
  // The DB answers a server request after all the mail it had queued for us, so once the
  // answer is in, so is everything the DB sent before it heard from us.
  MOOSMSG_LIST answers;
  if (IsConnected() && ServerRequest("VAR_SUMMARY", answers, kDrainMaxPeriod)) {
    takeWaitingMail();
  } else {
    // No answer (no DB, or it is not answering): take mail until the line goes quiet.
    const double start = realNow();
    double last_mail = start;
    while (realNow() - start < kDrainMaxPeriod && realNow() - last_mail < kDrainQuietPeriod) {
      if (takeWaitingMail())
        last_mail = realNow();
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  const uint64_t lines = session_.linesLogged();
  const std::string folder = session_.folder();
  if (session_.close())
    std::cout << "pLogger closed " << folder << " (" << lines << " lines)\n";
  else
    std::cerr << GetAppName() << ": closed " << folder << " but " << session_.bytesDropped()
              << " bytes could not be written: " << session_.problem() << "\n";
  RequestQuit();
}

void PLogger::checkWriter() {
  const std::string problem = session_.problem();
  const uint64_t dropped = session_.bytesDropped();
  if (problem.empty() && dropped == 0) {
    retractRunWarning();
    return;
  }
  std::string text = problem.empty() ? std::string("log writing recovered") : problem;
  if (dropped > 0) text += " (" + std::to_string(dropped) + " bytes dropped)";
  runWarning("log write failed: " + text);
}

void PLogger::checkMonitors(double now) {
  for (auto& [var, logged] : logged_) {
    if (!logged.request.monitor || logged.reported_missing) continue;
    if (now - logged.last_heard < kMonitorSilence) continue;
    logged.reported_missing = true;
    const std::string text = "Monitored Variable \"" + var + "\" is not appearing";
    std::cout << text << "\n";
    Notify("MOOS_DEBUG", GetAppName() + ": " + text);
  }
}

void PLogger::runWarning(const std::string& text) {
  if (text == run_warning_) return;
  run_warning_ = text;
  std::cerr << GetAppName() << ": " << text << "\n";
  Notify("MOOS_DEBUG", GetAppName() + ": " + text);
  SetAppError(true, text);
}

void PLogger::retractRunWarning() {
  if (run_warning_.empty()) return;
  std::cerr << GetAppName() << ": log writing works again\n";
  run_warning_.clear();
  SetAppError(false);
}
