#include "CMOOSApp.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include "InProcessComms.h"
#include "LockStepProtocol.h"
#include "LockStepSettings.h"
#include "MBUtils.h"
#include "MOOSAsyncCommClient.h"
#include "MOOSRandomSeed.h"

#ifndef MOOSIVP_VERSION
#define MOOSIVP_VERSION "unknown"
#endif

namespace {

constexpr double kStatusPeriod = 2.0;  // MOOS seconds between <APPNAME>_STATUS posts
// Longest the loop sleeps before looking at the quit-signal flag again.
constexpr auto kSignalPoll = std::chrono::milliseconds(100);

// SIGINT/SIGTERM (pAntler stopping a mission, Ctrl-C) end Run() through this flag so the
// outbox is flushed; a second signal kills as usual.
std::atomic<bool> g_quit_signal{false};
extern "C" void onQuitSignal(int sig) {
  g_quit_signal = true;
  std::signal(sig, SIG_DFL);
}

template <class T>
ParamTable::Handler store(std::optional<T>& slot, bool (*parse)(T&, const std::string&),
                          const char* expected) {
  return [&slot, parse, expected](const std::string& v, std::string& why) {
    T value{};
    if (!parse(value, v)) {
      why = expected;
      return false;
    }
    slot = value;
    return true;
  };
}

bool parseDouble(double& d, const std::string& s) { return setDoubleOnString(d, s); }
bool parseInt(int& i, const std::string& s) { return setIntOnString(i, s); }
bool parseBool(bool& b, const std::string& s) { return setBooleanOnString(b, s); }

// A port as written in the mission file or on the command line. Anything outside the TCP
// range becomes 0, "not specified", rather than an undefined cast from a huge double.
int portNumber(double value) { return value >= 0 && value <= 65535 ? static_cast<int>(value) : 0; }

template <class T>
std::optional<T> firstOf(const std::optional<T>& a, const std::optional<T>& b,
                         const std::optional<T>& c) {
  return a ? a : b ? b : c;
}

using Clock = std::chrono::steady_clock;

Clock::duration realSeconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

CMOOSApp::CMOOSApp() { DeclareBaseParams(); }

CMOOSApp::~CMOOSApp() {
  if (auto* client = dynamic_cast<MOOSAsyncCommClient*>(owned_comms_.get())) client->Close(true);
}

void CMOOSApp::DeclareBaseParams() {
  ParamTable& t = base_params_;
  t.add("AppTick", "double", "5", "Iterate() rate in Hz of MOOS time (<= 0: as fast as possible)",
        store(block_.app_tick, parseDouble, "expected a number"));
  t.add("CommsTick", "double", "5",
        "comms rate in Hz (the asynchronous client sends at once; kept for compatibility)",
        store(block_.comms_tick, parseDouble, "expected a number"));
  t.add("MaxAppTick", "double", "5",
        "cap in Hz on Iterate()/mail in iterate modes 1 and 2 (0: no cap)",
        store(block_.max_app_tick, parseDouble, "expected a number"));
  t.add("IterateMode", "int 0|1|2", "0",
        "0: mail and Iterate at AppTick; 1: Iterate on mail arrival; 2: mail at once",
        store(block_.iterate_mode, parseInt, "expected 0, 1 or 2"));
  t.add("moos_app_tick", "double", "", "AppTick, below --moos_app_tick= in precedence",
        store(block_.moos_app_tick, parseDouble, "expected a number"));
  t.add("moos_max_app_tick", "double", "", "MaxAppTick, below --moos_max_app_tick=",
        store(block_.moos_max_app_tick, parseDouble, "expected a number"));
  t.add("moos_iterate_mode", "int", "", "IterateMode, below --moos_iterate_mode=",
        store(block_.moos_iterate_mode, parseInt, "expected 0, 1 or 2"));
  t.add("moos_time_warp", "double", "", "time warp for this app, above the global MOOSTimeWarp",
        store(block_.moos_time_warp, parseDouble, "expected a number"));
  t.add("moos_quiet", "bool", "false", "no connection messages",
        store(block_.quiet, parseBool, "expected true or false"));
  t.add("SortMailByTime", "bool", "true", "hand mail to OnNewMail() sorted by time stamp",
        store(block_.sort_mail, parseBool, "expected true or false"));
  t.add("moos_no_sort_mail", "bool", "false", "hand mail over in arrival order",
        store(block_.no_sort_mail, parseBool, "expected true or false"));
  t.add("CatchCommandMessages", "bool", "false", "route <APPNAME>_CMD mail to OnCommandMsg()",
        store(block_.catch_commands, parseBool, "expected true or false"));
  t.add("moos_filter_command", "bool", "false", "same as CatchCommandMessages",
        store(block_.filter_command, parseBool, "expected true or false"));
}

// ---- configuration --------------------------------------------------------------------

void CMOOSApp::Configure(const std::string& name, const MissionFile& mission) {
  app_name_ = name;
  const AppCommandLine& cl = command_line_;
  moos_name_ = cl.value("moos_name").value_or(name);
  m_MissionReader.SetFile(mission, name);
  for (const std::string& p : mission.problems()) OnConfigWarning(p);

  // The block, split between the framework's parameters and the app's.
  block_ = {};
  std::vector<ConfigParam> base, own;
  for (const ConfigParam& p : mission.block(name))
    (base_params_.find(p.name) && !params_.find(p.name) ? base : own).push_back(p);
  for (const std::string& w : base_params_.apply(base, mission)) OnConfigWarning(w);
  if (!strict_params_)
    own.erase(std::remove_if(own.begin(), own.end(),
                             [this](const ConfigParam& p) { return !params_.find(p.name); }),
              own.end());
  for (const std::string& w : params_.apply(own, mission, &base_params_)) OnConfigWarning(w);
  if (!block_optional_ && !params_.empty() && !mission.path().empty() && !mission.hasBlock(name))
    OnConfigWarning(mission.path() + ": no ProcessConfig block for " + name);

  // Time warp: command line > block moos_time_warp > global MOOSTimeWarp; any factor > 0.
  double warp = 1;
  if (auto g = mission.globalDouble("MOOSTimeWarp"); g && *g > 0) warp = *g;
  if (block_.moos_time_warp && *block_.moos_time_warp > 0) warp = *block_.moos_time_warp;
  if (auto w = cl.timeWarp()) warp = *w;
  // Lock-step (docs/lockstep.md): the app's clock starts where the DB's does and moves only
  // when the DB grants a tick; the warp means nothing then. Random draws repeat too.
  std::vector<std::string> lockstep_problems;
  auto lockstep = LockStepSettings::fromMission(mission, &lockstep_problems);
  for (const std::string& p : lockstep_problems) OnConfigWarning(p);
  lockstep_configured_ = lockstep && !lockstep_observer_;
  if (lockstep_configured_) {
    warp = 1;
    SetMOOSLockStep(true, lockstep->start);
  }
  if (lockstep) SetMOOSRandomSeedBase(lockstep->seed);
  SetMOOSTimeWarp(warp);

  if (auto h = mission.global("ServerHost"); h && !h->empty()) server_host_ = *h;
  if (auto p = mission.globalDouble("ServerPort")) server_port_ = portNumber(*p);
  if (auto h = cl.value("moos_host")) server_host_ = *h;
  // strtol, unlike atoi, is defined on overflow; its integer prefix is what atoi read.
  if (auto p = cl.value("moos_port"); p && isNumber(*p))
    server_port_ = portNumber(static_cast<double>(std::strtol(p->c_str(), nullptr, 10)));

  // Ticks, with the original's precedence: the block's own name beats the command line,
  // which beats the block's moos_* spelling.
  auto cl_double = [&](const char* key) -> std::optional<double> {
    auto v = cl.value(key);
    if (!v || !isNumber(*v)) return std::nullopt;
    return std::atof(v->c_str());
  };
  if (auto v = firstOf(block_.app_tick, cl_double("moos_app_tick"), block_.moos_app_tick))
    app_tick_ = *v;
  if (auto v =
          firstOf(block_.max_app_tick, cl_double("moos_max_app_tick"), block_.moos_max_app_tick))
    max_app_tick_ = *v;
  if (auto it = cl.options.find("moos_comms_tick"); it != cl.options.end() && isNumber(it->second))
    comms_tick_ = std::atof(it->second.c_str());
  else if (block_.comms_tick)
    comms_tick_ = *block_.comms_tick;
  if (comms_tick_ < 0) comms_tick_ = 1;
  std::optional<double> cl_mode = cl_double("moos_iterate_mode");
  std::optional<int> mode = firstOf(
      block_.iterate_mode,
      // Clamped before the cast: "1e99" would not fit an int.
      cl_mode ? std::optional<int>(static_cast<int>(std::clamp(*cl_mode, 0.0, 2.0))) : std::nullopt,
      block_.moos_iterate_mode);
  if (mode) SetIterateMode(*mode);

  sort_mail_ = !(cl.flag("moos_no_sort_mail") || block_.no_sort_mail.value_or(false)) &&
               block_.sort_mail.value_or(true);
  catch_commands_ = cl.flag("moos_filter_command") || block_.filter_command.value_or(false) ||
                    block_.catch_commands.value_or(false);
  quiet_ = cl.flag("moos_quiet") || block_.quiet.value_or(false);
  no_comms_ = cl.flag("moos_no_comms");
  quit_on_iterate_fail_ = cl.flag("moos_quit_on_iterate_fail");
}

void CMOOSApp::OnConfigWarning(const std::string& warning) {
  std::fprintf(stderr, "%s: config warning: %s\n", app_name_.c_str(), warning.c_str());
}

void CMOOSApp::SetAppFreq(double hz, double max_hz) {
  app_tick_ = hz;
  if (max_hz >= 0) max_app_tick_ = max_hz;
}

void CMOOSApp::SetIterateMode(int mode) { iterate_mode_ = std::clamp(mode, 0, 2); }

void CMOOSApp::SetAppError(bool error, const std::string& reason) {
  app_error_ = error;
  app_error_reason_ = error ? reason : std::string();
}

// ---- lifecycle ------------------------------------------------------------------------

int CMOOSApp::Main(int argc, char* argv[], const std::string& default_name) {
  command_line_ = AppCommandLine::parse(argc, argv);
  const AppCommandLine& cl = command_line_;
  std::string name = default_name;
  if (auto it = cl.options.find("moos_app_name"); it != cl.options.end()) name = it->second;
  if (!cl.alias.empty()) name = cl.alias;
  app_name_ = name;
  if (cl.help) return PrintHelp(std::cout), 0;
  if (cl.example) return PrintExample(std::cout), 0;
  if (cl.interface) return PrintInterface(std::cout), 0;
  if (cl.version) return PrintVersion(std::cout), 0;
  std::signal(SIGINT, onQuitSignal);
  std::signal(SIGTERM, onQuitSignal);
  if (cl.mission_file.empty() && mission_required_) {
    std::cerr << name << ": no mission file (*.moos) given\n\n";
    PrintHelp(std::cerr);
    return 1;
  }
  return Run(name, cl.mission_file) ? 0 : 1;
}

bool CMOOSApp::Run(const std::string& name, const std::string& mission_file, int argc,
                   char* argv[]) {
  command_line_ = AppCommandLine::parse(argc, argv);
  return Run(name, mission_file);
}

bool CMOOSApp::Run(const std::string& name, const std::string& mission_file) {
  MissionFile mission = MissionFile::fromString("", "");
  if (!mission_file.empty()) {
    std::string error;
    if (auto loaded = MissionFile::load(mission_file, error))
      mission = std::move(*loaded);
    else if (!command_line_.flag("moos_quiet"))
      std::fprintf(stderr, "note mission file %s was not found\n", mission_file.c_str());
  }
  Configure(name, mission);
  MOOSAsyncCommClient* client = nullptr;
  if (no_comms_) {
    owned_comms_ = std::make_unique<InProcessComms>(moos_name_);
  } else {
    if (server_port_ <= 0 || server_port_ > 65535) {
      std::fprintf(stderr, "%s: MOOS Server port not specified\n", name.c_str());
      return false;
    }
    auto owned = std::make_unique<MOOSAsyncCommClient>();
    client = owned.get();
    owned_comms_ = std::move(owned);
  }
  Attach(*owned_comms_);
  if (client) {
    // Started before OnStartUp so that what OnStartUp posts is queued for the DB.
    MOOSClientOptions options;
    options.host = server_host_;
    options.port = server_port_;
    options.name = moos_name_;
    options.quiet = quiet_;
    // Offered to every DB; only one whose welcome says it runs lock-step takes it up.
    if (!lockstep_observer_) options.lockstep_period = LockStepPeriod();
    if (!client->Run(options)) return false;
  }
  bool ok = Begin();
  if (ok) {
    Loop();
    OnQuit();
  }
  if (client) client->Close(true);
  return ok;
}

bool CMOOSApp::StartUp(const std::string& name, const MissionFile& mission, MOOSComms& comms) {
  Configure(name, mission);
  Attach(comms);
  return Begin();
}

void CMOOSApp::Attach(MOOSComms& comms) {
  comms_ = &comms;
  comms.SetOnConnectCallBack([this] { OnCommsEvent(true); });
  comms.SetOnDisconnectCallBack([this] { OnCommsEvent(false); });
  // In mode 0 mail waits for the next tick anyway, so it need not wake the loop.
  comms.SetOnMailCallBack([this] {
    if (iterate_mode_ != 0 || lockstep_active_) Wake();
  });
}

bool CMOOSApp::Begin() {
  start_time_ = MOOSTime();
  last_status_time_ = start_time_;
  quit_ = false;
  return OnStartUp();
}

void CMOOSApp::OnCommsEvent(bool connected) {
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    comms_events_.push_back(connected);
    woken_ = true;
  }
  wake_cv_.notify_one();
}

void CMOOSApp::Wake() {
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    woken_ = true;
  }
  wake_cv_.notify_one();
}

void CMOOSApp::RequestQuit() {
  quit_ = true;
  Wake();
}

bool CMOOSApp::Step() {
  HandleConnectionEvents();
  DeliverMail();
  DoIterate();
  return !quit_;
}

void CMOOSApp::HandleConnectionEvents() {
  std::vector<bool> events;
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    events.swap(comms_events_);
  }
  for (bool connected : events) {
    if (connected == was_connected_) continue;
    was_connected_ = connected;
    if (connected) {
      if (catch_commands_) Register(toupper(app_name_) + "_CMD", 0);
      OnConnectToServer();
    } else {
      OnDisconnectFromServer();
    }
  }
}

bool CMOOSApp::DeliverMail() {
  if (!comms_) return false;
  MOOSMSG_LIST mail;
  if (!comms_->Fetch(mail)) return false;
  DispatchMail(mail);
  return true;
}

void CMOOSApp::DispatchMail(MOOSMSG_LIST& mail) {
  if (sort_mail_)  // std::list::sort is stable: equal stamps keep their arrival order
    mail.sort([](const CMOOSMsg& a, const CMOOSMsg& b) { return a.GetTime() < b.GetTime(); });
  if (catch_commands_) {
    std::string cmd = toupper(app_name_) + "_CMD";
    for (auto it = mail.begin(); it != mail.end();) {
      if (it->GetKey() == cmd) {
        OnCommandMsg(*it);
        it = mail.erase(it);
      } else {
        ++it;
      }
    }
  }
  if (!mail.empty()) OnNewMail(mail);
}

void CMOOSApp::DoIterate() {
  if (!Iterate() && quit_on_iterate_fail_) RequestQuit();
  PostStatusIfDue();
}

void CMOOSApp::PostStatusIfDue() {
  if (!comms_ || !comms_->IsConnected()) return;
  double now = MOOSTime();
  if (now - last_status_time_ < kStatusPeriod) return;
  last_status_time_ = now;
  std::string var = toupper(app_name_) + "_STATUS";
  {
    std::lock_guard<std::mutex> lock(names_mutex_);
    published_.insert(var);  // a status lists itself among the publications
  }
  Notify(var, MakeStatusString());
}

void CMOOSApp::Loop() {
  if (lockstep_configured_ && LockStepLoop()) return;
  WallClockLoop();
}

// One loop turn per wake-up: connection events first, then mail, then Iterate when due,
// so neither mail nor Iterate can starve the other (mail is fetched whole each turn and
// Iterate runs on its own clock).
void CMOOSApp::WallClockLoop() {
  double warp = GetMOOSTimeWarp();
  auto period = [&](double hz) {
    return hz > 0 ? realSeconds(1.0 / (hz * warp)) : Clock::duration(0);
  };
  Clock::time_point next_iterate = Clock::now();
  Clock::time_point last_mail = Clock::time_point::min();
  while (!quit_) {
    if (g_quit_signal) break;
    HandleConnectionEvents();
    // A DB that runs lock-step though this app's mission file did not say so.
    if (!lockstep_observer_ && comms_->InLockStep()) {
      SetMOOSLockStep(true, MOOSTime());
      if (LockStepLoop()) return;
    }
    Clock::duration tick = period(app_tick_);
    Clock::duration min_gap = period(max_app_tick_);
    Clock::time_point now = Clock::now();
    bool mail_due = iterate_mode_ != 0 && comms_->HasMail() &&
                    (last_mail == Clock::time_point::min() || now - last_mail >= min_gap);
    bool iterate_due = now >= next_iterate || (iterate_mode_ == 1 && mail_due);
    if (mail_due || iterate_due) {
      DeliverMail();
      last_mail = now;
    }
    if (iterate_due) {
      DoIterate();
      next_iterate += tick;
      if (next_iterate < now || iterate_mode_ == 1) next_iterate = now + tick;
    }
    if (quit_) break;
    Clock::time_point until = next_iterate;
    if (iterate_mode_ != 0 && comms_->HasMail()) until = std::min(until, last_mail + min_gap);
    if (tick == Clock::duration(0)) {
      std::this_thread::yield();
      continue;
    }
    until = std::min(until, Clock::now() + kSignalPoll);
    std::unique_lock<std::mutex> lock(wake_mutex_);
    wake_cv_.wait_until(lock, until, [this] { return woken_ || quit_; });
    woken_ = false;
  }
}

double CMOOSApp::LockStepPeriod() const {
  // "As fast as possible" has no meaning on a simulated clock: the MaxAppTick cap, or 100 Hz.
  if (app_tick_ > 0) return 1.0 / app_tick_;
  return max_app_tick_ > 0 ? 1.0 / max_app_tick_ : 0.01;
}

// Each tick: the clock moves to the granted time, the mail sent before the tick goes to
// OnNewMail, Iterate runs (iterate modes 1 and 2 behave as mode 0: the DB ticks the app at
// its AppTick), and the answer goes out after the tick's posts, so the DB has them first.
bool CMOOSApp::LockStepLoop() {
  lockstep_active_ = true;
  while (!quit_) {
    if (g_quit_signal) break;
    HandleConnectionEvents();
    if (comms_->GetLockStepLink() == MOOSComms::LockStepLink::WallClock) {
      lockstep_active_ = false;
      if (lockstep_configured_)
        std::fprintf(stderr,
                     "%s: the mission file says LockStep = true, but the MOOSDB at %s:%d does not "
                     "run lock-step; running on the wall clock\n",
                     app_name_.c_str(), server_host_.c_str(), server_port_);
      lockstep_configured_ = false;
      SetMOOSLockStep(false);
      return false;
    }
    MOOSMSG_LIST fetched;
    comms_->Fetch(fetched);
    lockstep_inbox_.add(fetched);
    MOOSMSG_LIST mail;
    if (std::optional<double> t = lockstep_inbox_.takeTick(mail)) {
      SetMOOSLockStepTime(*t);
      DispatchMail(mail);
      DoIterate();
      lockstep::Done done;
      done.period = LockStepPeriod();
      done.leave = quit_;
      done.halt = done.leave && halt_clock_on_quit_;
      comms_->Notify(lockstep::kDoneVar, lockstep::encodeDone(done));
      continue;
    }
    // The tick wakes this thread itself where the transport lets it read here.
    if (comms_->ReadMailInline(std::chrono::duration<double>(kSignalPoll).count())) continue;
    std::unique_lock<std::mutex> lock(wake_mutex_);
    wake_cv_.wait_until(lock, Clock::now() + kSignalPoll, [this] { return woken_ || quit_; });
    woken_ = false;
  }
  return true;
}

// ---- comms wrappers ---------------------------------------------------------------------

bool CMOOSApp::RecordPost(const std::string& var, bool ok) {
  if (ok) {
    std::lock_guard<std::mutex> lock(names_mutex_);
    published_.insert(var);
  }
  return ok;
}

bool CMOOSApp::Notify(const std::string& var, double value, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, time));
}
bool CMOOSApp::Notify(const std::string& var, double value, const std::string& source_aux,
                      double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, source_aux, time));
}
bool CMOOSApp::Notify(const std::string& var, const std::string& value, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, time));
}
bool CMOOSApp::Notify(const std::string& var, const std::string& value,
                      const std::string& source_aux, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, source_aux, time));
}
bool CMOOSApp::Notify(const std::string& var, const char* value, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, time));
}
bool CMOOSApp::Notify(const std::string& var, const char* value, const std::string& source_aux,
                      double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, value, source_aux, time));
}
bool CMOOSApp::Notify(const std::string& var, const void* data, size_t size, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, data, size, time));
}
bool CMOOSApp::Notify(const std::string& var, const void* data, size_t size,
                      const std::string& source_aux, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, data, size, source_aux, time));
}
bool CMOOSApp::Notify(const std::string& var, const std::vector<unsigned char>& data, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, data, time));
}
bool CMOOSApp::Notify(const std::string& var, const std::vector<unsigned char>& data,
                      const std::string& source_aux, double time) {
  return RecordPost(var, comms_ && comms_->Notify(var, data, source_aux, time));
}

bool CMOOSApp::Register(const std::string& var, double interval) {
  if (!comms_ || !comms_->Register(var, interval)) return false;
  std::lock_guard<std::mutex> lock(names_mutex_);
  subscribed_.insert(var);
  return true;
}

bool CMOOSApp::Register(const std::string& var_pattern, const std::string& app_pattern,
                        double interval) {
  return comms_ && comms_->Register(var_pattern, app_pattern, interval);
}

bool CMOOSApp::UnRegister(const std::string& var) {
  {
    std::lock_guard<std::mutex> lock(names_mutex_);
    subscribed_.erase(var);
  }
  return comms_ && comms_->UnRegister(var);
}

bool CMOOSApp::UnRegister(const std::string& var_pattern, const std::string& app_pattern) {
  return comms_ && comms_->UnRegister(var_pattern, app_pattern);
}

bool CMOOSApp::ServerRequest(const std::string& what, MOOSMSG_LIST& answers, double timeout_s) {
  return comms_ && comms_->ServerRequest(what, answers, timeout_s);
}

std::string CMOOSApp::GetCommunityName() const {
  return comms_ ? comms_->GetCommunityName() : std::string();
}

bool CMOOSApp::IsConnected() const { return comms_ && comms_->IsConnected(); }

// ---- reports ------------------------------------------------------------------------------

std::string CMOOSApp::MakeStatusString() {
  std::ostringstream out;
  out << "AppErrorFlag=" << (app_error_ ? "true" : "false");
  if (app_error_) out << ",AppErrorReason=" << app_error_reason_;
  out << ",Uptime=" << MOOSTime() - start_time_;
  if (IsMOOSLockStep()) {
    // Loads and memory differ from run to run; lock-step reports must not.
    out << ",cpuload=0,memory_kb=0,memory_max_kb=0";
  } else {
    ProcessMonitor::Sample s = process_monitor_.sample();
    if (s.cpu_percent >= 0) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.4g", s.cpu_percent);
      out << ",cpuload=" << buf;
    }
    if (s.memory_kb >= 0) out << ",memory_kb=" << s.memory_kb;
    if (s.memory_max_kb >= 0) out << ",memory_max_kb=" << s.memory_max_kb;
  }
  out << ",MOOSName=" << app_name_;
  std::lock_guard<std::mutex> lock(names_mutex_);
  out << ",Publishing=\"";
  for (const std::string& v : published_) out << v << ",";
  out << "\",Subscribing=\"";
  for (const std::string& v : subscribed_) out << v << ",";
  out << "\"";
  return out.str();
}

void CMOOSApp::PrintHelp(std::ostream& out) const {
  const std::string& n = app_name_;
  out << "Usage: " << n << " file.moos [OPTIONS]\n\n";
  if (!synopsis_.empty()) out << synopsis_ << "\n\n";
  out << "Options:\n"
      << "  --alias=<ProcessName>\n      Launch " << n << " with the given process name.\n"
      << "  --example, -e\n      Display an example MOOS configuration block.\n"
      << "  --help, -h\n      Display this help message.\n"
      << "  --interface, -i\n      Display MOOS publications and subscriptions.\n"
      << "  --version, -v\n      Display the release version.\n"
      << "  --moos_host=<host> --moos_port=<port>\n      The MOOSDB to connect to.\n"
      << "  --moos_time_warp=<W>, --MOOSTimeWarp=<W>\n      Time warp (overrides the file).\n"
      << "  --moos_name=<name>\n      Name to register with the MOOSDB.\n"
      << "  --moos_app_tick=<Hz> --moos_max_app_tick=<Hz> --moos_iterate_mode=<0|1|2>\n"
      << "  --moos_comms_tick <Hz> --moos_app_name <name>\n"
      << "  --moos_quiet --moos_no_sort_mail --moos_filter_command --moos_no_comms\n"
      << "  --moos_quit_on_iterate_fail\n\n"
      << "Note: If argv[2] does not otherwise match a known option, then it will be\n"
      << "      interpreted as a run alias. This is to support pAntler launching conventions.\n";
  if (!params_.empty())
    out << "\nConfiguration parameters (ProcessConfig = " << n << "):\n" << params_.helpText();
  out << "\nParameters every app reads from its block:\n" << base_params_.helpText();
}

void CMOOSApp::PrintExample(std::ostream& out) const {
  std::string bar(70, '=');
  out << bar << "\n"
      << app_name_ << " Example MOOS Configuration\n"
      << bar << "\n\n"
      << "ProcessConfig = " << app_name_ << "\n{\n"
      << "  AppTick   = " << doubleToStringX(app_tick_, 6) << "\n"
      << "  CommsTick = " << doubleToStringX(comms_tick_, 6) << "\n";
  if (!params_.empty()) out << "\n" << params_.exampleLines();
  out << "}\n";
}

void CMOOSApp::PrintInterface(std::ostream& out) const { out << interface_.text(app_name_); }

void CMOOSApp::PrintVersion(std::ostream& out) const {
  out << app_name_ << " (moosivp " << MOOSIVP_VERSION << ")\n";
}
