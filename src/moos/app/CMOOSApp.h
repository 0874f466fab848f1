// The MOOS application base class (users guide ch. 4, spec §9.4, essentials.md §1.5-1.6).
// Derive, override OnStartUp / OnConnectToServer / OnNewMail / Iterate, declare parameters in
// Params() and variables in Interface() in the constructor, and call Main() from main():
//
//   int main(int argc, char* argv[]) { MyApp app; return app.Main(argc, argv, "pMyApp"); }
//
// Lifecycle: read the mission file (time warp, ticks, the parameter table), OnStartUp(),
// connect; then, on the app thread only: OnConnectToServer() after every (re)connect,
// OnDisconnectFromServer() after every loss, mail sorted by time into OnNewMail() before
// each Iterate(), and <APPNAME>_STATUS every 2 s of MOOS time while connected. All virtuals
// run on the app thread, so app state needs no locking.
//
// App logic is testable without a MOOSDB: StartUp() with an InProcessComms, then Step().
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "AppCommandLine.h"
#include "InterfaceTable.h"
#include "LockStepInbox.h"
#include "MOOSComms.h"
#include "MOOSMsg.h"
#include "MOOSTime.h"
#include "MissionReader.h"
#include "ParamTable.h"
#include "ProcessMonitor.h"

class CMOOSApp {
 public:
  CMOOSApp();
  virtual ~CMOOSApp();
  CMOOSApp(const CMOOSApp&) = delete;
  CMOOSApp& operator=(const CMOOSApp&) = delete;

  // The standard main(): parses the command line, answers --help/--example/--interface/
  // --version (exit code 0), then runs under the alias or `default_name`. Returns the
  // process exit code (0 after a normal quit).
  int Main(int argc, char* argv[], const std::string& default_name);

  // Runs the app until RequestQuit(), SIGINT/SIGTERM (under Main) or, with
  // --moos_quit_on_iterate_fail, Iterate() returning false. Returns false if OnStartUp()
  // fails or no usable port is configured. The argc/argv form also applies the core switches.
  bool Run(const std::string& name, const std::string& mission_file);
  bool Run(const std::string& name, const std::string& mission_file, int argc, char* argv[]);
  // Thread-safe; Run() returns after the current step.
  void RequestQuit();

  // Step-wise lifecycle without sockets (unit tests, embedding). StartUp reads the
  // configuration from `mission` exactly as Run would, attaches `comms` (which must stay
  // alive while the app is stepped), and calls OnStartUp(). Step() does one loop turn:
  // connection events, all waiting mail into OnNewMail(), Iterate(), _STATUS when due.
  bool StartUp(const std::string& name, const MissionFile& mission, MOOSComms& comms);
  bool Step();

  // Posting. Names the app posts are listed in its _STATUS `Publishing=` field.
  bool Notify(const std::string& var, double value, double time = -1);
  bool Notify(const std::string& var, double value, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const std::string& value, double time = -1);
  bool Notify(const std::string& var, const std::string& value, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const char* value, double time = -1);
  bool Notify(const std::string& var, const char* value, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const void* data, size_t size, double time = -1);
  bool Notify(const std::string& var, const void* data, size_t size, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const std::vector<unsigned char>& data, double time = -1);
  bool Notify(const std::string& var, const std::vector<unsigned char>& data,
              const std::string& source_aux, double time = -1);

  // Subscriptions are kept by the comms layer and restored after a reconnect, so
  // registering once (in OnStartUp or OnConnectToServer) is enough.
  bool Register(const std::string& var, double interval = 0);
  bool Register(const std::string& var_pattern, const std::string& app_pattern, double interval);
  bool UnRegister(const std::string& var);
  bool UnRegister(const std::string& var_pattern, const std::string& app_pattern);
  bool ServerRequest(const std::string& what, MOOSMSG_LIST& answers, double timeout_s = 2.0);
  // Posts `text` on MOOS_DEBUG, as the original does.
  bool MOOSDebugWrite(const std::string& text) { return Notify("MOOS_DEBUG", text); }

  // Run name (alias), used for the ProcessConfig block and <APPNAME>_STATUS.
  const std::string& GetAppName() const { return app_name_; }
  // Name registered with the DB: the run name unless --moos_name= is given.
  const std::string& GetMOOSName() const { return moos_name_; }
  std::string GetCommunityName() const;
  bool IsConnected() const;
  const std::string& GetServerHost() const { return server_host_; }
  int GetServerPort() const { return server_port_; }

  double GetAppFreq() const { return app_tick_; }
  // AppTick in Hz of MOOS time (<= 0: as fast as possible); max_hz caps modes 1 and 2.
  void SetAppFreq(double hz, double max_hz = -1);
  double GetCommsFreq() const { return comms_tick_; }
  void SetCommsFreq(double hz) { comms_tick_ = hz; }
  int GetIterateMode() const { return iterate_mode_; }
  void SetIterateMode(int mode);
  double GetAppStartTime() const { return start_time_; }
  // Shown in _STATUS as AppErrorFlag / AppErrorReason.
  void SetAppError(bool error, const std::string& reason = "");

  // Declarations (fill them in the derived constructor).
  ParamTable& Params() { return params_; }
  InterfaceTable& Interface() { return interface_; }
  // One paragraph printed at the top of --help.
  void SetAppSynopsis(const std::string& text) { synopsis_ = text; }
  // Apps that parse their block by hand call this so undeclared names are not refused.
  void AllowUndeclaredParams() { strict_params_ = false; }
  // An app that can run with host/port from its command line only (uPokeDB, uXMS).
  void SetMissionFileRequired(bool required) { mission_required_ = required; }
  // An app that runs on defaults without a ProcessConfig block and says nothing when it has
  // none (pRealm, 68.2).
  void SetConfigBlockOptional() { block_optional_ = true; }
  // Lock-step (docs/lockstep.md). An observer (a tool that watches or pokes: uXMS, uPokeDB,
  // uQueryDB) stays out of a lock-step community's clock: it runs on the wall clock, gets
  // its mail as it is posted, and the DB stamps its posts with the community's time.
  void SetLockStepObserver() { lockstep_observer_ = true; }
  // This app quitting in lock-step stops the community's clock: the run is over, and the
  // logs end at the same instant on every rerun (uMayFinish).
  void HaltClockOnQuit() { halt_clock_on_quit_ = true; }
  // Ticking on a lock-step DB's clock.
  bool InLockStep() const { return lockstep_active_; }
  const AppCommandLine& CommandLine() const { return command_line_; }
  // Main() and Run(name, file, argc, argv) set this; StartUp() users may set it themselves.
  void SetCommandLine(AppCommandLine cl) { command_line_ = std::move(cl); }

  // --help / --example / --interface / --version texts.
  virtual void PrintHelp(std::ostream& out) const;
  virtual void PrintExample(std::ostream& out) const;
  virtual void PrintInterface(std::ostream& out) const;
  virtual void PrintVersion(std::ostream& out) const;

 protected:
  virtual bool OnStartUp() { return true; }
  virtual bool OnConnectToServer() { return true; }
  virtual bool OnDisconnectFromServer() { return true; }
  virtual bool OnNewMail(MOOSMSG_LIST& /*mail*/) { return true; }
  virtual bool Iterate() { return true; }
  // After the loop ends (RequestQuit, SIGINT/SIGTERM), on the app thread, while the comms
  // are still open: last posts are flushed after it returns.
  virtual void OnQuit() {}
  // With --moos_filter_command / CatchCommandMessages: mail on <APPNAME>_CMD goes here.
  virtual bool OnCommandMsg(CMOOSMsg /*msg*/) { return true; }
  // The value of <APPNAME>_STATUS (spec §9.4). Overriders should extend the base string.
  virtual std::string MakeStatusString();
  // A configuration problem ("file:line: what"). The base prints it on stderr;
  // AppCastingMOOSApp turns it into an appcast configuration warning.
  virtual void OnConfigWarning(const std::string& warning);

  // The parameters the framework itself reads from every block (AppTick, CommsTick,
  // MaxAppTick, IterateMode, moos_*...). Subclass frameworks add theirs here.
  ParamTable& BaseParams() { return base_params_; }
  MOOSComms* Comms() { return comms_; }

  MissionReader m_MissionReader;

 private:
  // Values of the framework's own parameters as found in the block; Configure() resolves
  // them against the command line with the original's precedence (essentials.md §1.5).
  struct BlockSettings {
    std::optional<double> app_tick, moos_app_tick, max_app_tick, moos_max_app_tick, comms_tick,
        moos_time_warp;
    std::optional<int> iterate_mode, moos_iterate_mode;
    std::optional<bool> quiet, sort_mail, no_sort_mail, catch_commands, filter_command;
  };
  void DeclareBaseParams();
  void Configure(const std::string& name, const MissionFile& mission);
  void Attach(MOOSComms& comms);
  bool Begin();
  void HandleConnectionEvents();
  bool DeliverMail();
  void DispatchMail(MOOSMSG_LIST& mail);
  void DoIterate();
  void PostStatusIfDue();
  void Loop();
  void WallClockLoop();
  // Iterates on the DB's ticks; false (at once) if the DB turns out not to run lock-step.
  bool LockStepLoop();
  // The tick period this app asks a lock-step DB for, in simulated seconds.
  double LockStepPeriod() const;
  void Wake();
  void OnCommsEvent(bool connected);
  bool RecordPost(const std::string& var, bool ok);

  std::string app_name_;
  std::string moos_name_;
  std::string synopsis_;
  std::string server_host_ = "localhost";
  int server_port_ = 9000;
  double app_tick_ = 5;
  double max_app_tick_ = 5;
  double comms_tick_ = 5;
  std::atomic<int> iterate_mode_{0};  // read by the comms thread's mail callback
  bool sort_mail_ = true;
  bool catch_commands_ = false;
  bool quit_on_iterate_fail_ = false;
  bool quiet_ = false;
  bool no_comms_ = false;
  bool strict_params_ = true;
  bool mission_required_ = true;
  bool block_optional_ = false;
  bool app_error_ = false;
  std::string app_error_reason_;
  bool lockstep_observer_ = false;
  bool lockstep_configured_ = false;  // the mission says LockStep and this app takes part
  bool halt_clock_on_quit_ = false;
  std::atomic<bool> lockstep_active_{false};  // read by the comms thread's mail callback
  LockStepInbox lockstep_inbox_;
  double start_time_ = 0;
  double last_status_time_ = 0;
  BlockSettings block_;

  ParamTable params_;
  ParamTable base_params_;
  InterfaceTable interface_;
  AppCommandLine command_line_;
  ProcessMonitor process_monitor_;

  MOOSComms* comms_ = nullptr;
  std::unique_ptr<MOOSComms> owned_comms_;
  std::set<std::string> published_;
  std::set<std::string> subscribed_;
  mutable std::mutex names_mutex_;

  // Connection events arrive on the comms thread and are handled, in order, on the app
  // thread; `woken_` lets comms events and mail end the loop's wait early.
  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;
  bool woken_ = false;
  std::vector<bool> comms_events_;  // true = connected, false = disconnected
  std::atomic<bool> quit_{false};
  bool was_connected_ = false;
};
