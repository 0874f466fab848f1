#include "Community.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/process/v2/default_launcher.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "ChildCommand.h"
#include "MBUtils.h"
#include "ProgramLocator.h"

namespace bp = boost::process::v2;

namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(100);

// Runs in the child between fork and exec: its own process group, so a Ctrl-C typed at
// the terminal reaches only Antler (GentleKill); no signal blocked; and SIGTERM when Antler
// dies, so even a SIGKILLed Antler leaves no orphans behind.
struct ChildSetup {
  bool own_group = true;
  pid_t parent = getpid();
  template <typename Launcher, typename Path>
  bp::error_code on_exec_setup(Launcher&, const Path&, const char* const*&) {
    if (own_group) setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    // Antler may have died between the fork and the prctl.
    if (getppid() != parent) return bp::error_code(ECHILD, bp::system_category());
    return {};
  }
};

std::string padded(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

std::string number(int n) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d", n);
  return buf;
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

}  // namespace

Community::Community(AntlerConfig config, CommunityOptions options)
    : config_(std::move(config)),
      options_(std::move(options)),
      signals_(io_, SIGINT, SIGTERM, SIGQUIT),
      launch_timer_(io_),
      poll_timer_(io_) {}

int Community::run() {
  signals_.async_wait([this](const boost::system::error_code& ec, int) {
    if (!ec) stopAll();
  });
  scheduleLaunch();
  poll_timer_.expires_after(kPollPeriod);
  poll_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) poll();
  });
  io_.run();
  return 0;
}

void Community::post(std::function<void()> fn) { boost::asio::post(io_, std::move(fn)); }

void Community::say(const std::string& line, bool terse_too) {
  using V = CommunityOptions::Verbosity;
  if (options_.verbosity == V::Normal || (terse_too && options_.verbosity == V::Terse))
    std::cout << line << std::endl;
}

void Community::childEvent(const char* action, const Child& child) {
  if (options_.on_child_event) options_.on_child_event(action, child.program);
}

void Community::scheduleLaunch() {
  launching_done_ = false;
  next_launch_ = 0;
  launch_timer_.cancel();
  boost::asio::post(io_, [this, generation = ++launch_generation_] { launchNext(generation); });
}

void Community::launchNext(unsigned generation) {
  if (generation != launch_generation_) return;
  if (next_launch_ >= config_.launches.size()) {
    launching_done_ = true;
    if (options_.on_launching_done) options_.on_launching_done();
    if (children_.empty() && !options_.stay_alive) io_.stop();
    return;
  }
  const AntlerLaunch& launch = config_.launches[next_launch_++];
  if (!options_.select || options_.select(launch)) start(launch);
  // The pause follows every Run line, launched or not, as in the original.
  launch_timer_.expires_after(std::chrono::milliseconds(config_.ms_between_launches));
  launch_timer_.async_wait([this, generation](const boost::system::error_code& ec) {
    if (!ec) launchNext(generation);
  });
}

void Community::relaunch(AntlerConfig config, std::function<bool(const AntlerLaunch&)> select,
                         std::string mission_file) {
  stopChildren();
  config_ = std::move(config);
  options_.select = std::move(select);
  options_.mission_file = std::move(mission_file);
  scheduleLaunch();
}

void Community::start(const AntlerLaunch& launch) {
  const std::string& name = launch.run.moos_name;
  std::string wanted_program = programName(launch, config_);
  std::optional<std::string> program =
      locateProgram(wanted_program, options_.own_dir, options_.path_env);
  if (!program) {
    std::cerr << "pAntler: cannot launch " << name << ": program \"" << wanted_program
              << "\" not found ("
              << (wanted_program.find('/') != std::string::npos
                      ? std::string("no such executable file")
                      : "looked in " + options_.own_dir + " and on PATH")
              << ")" << std::endl;
    return;
  }

  std::string executable = *program;
  ChildCommand command = childCommand(launch, *program, options_.mission_file);
  bool in_xterm = false;
  if (launch.run.new_console) {
    std::optional<std::string> xterm = locateProgram("xterm", "", options_.path_env);
    if (options_.have_display && xterm) {
      in_xterm = true;
      executable = *xterm;
      command = xtermCommand(launch, *program, options_.mission_file, launch_counter_);
    } else {
      say("   NewConsole ignored for " + name + ": no X display or no xterm");
    }
  }

  bp::error_code ec;
  bp::default_process_launcher launcher;
  bp::process process = launcher(io_.get_executor(), ec, bp::filesystem::path(executable),
                                 command.args, ChildSetup{config_.gentle_kill, getpid()});
  if (ec) {
    // The failed child has exited already; reap it so it leaves no zombie.
    if (launcher.pid > 0) waitpid(launcher.pid, nullptr, 0);
    std::cerr << "pAntler: cannot launch " << name << " (" << executable << "): " << ec.message()
              << std::endl;
    return;
  }
  ++launch_counter_;
  if (in_xterm) ++launch_counter_;
  Child child{launch_counter_, launch.run.program, name, false, std::move(process)};
  size_t slash = launch.run.program.rfind('/');
  child.is_db = MOOSStrCmp(
      slash == std::string::npos ? launch.run.program : launch.run.program.substr(slash + 1),
      "MOOSDB");
  say("   [" + number(child.number) + "] Process: " + padded(child.program, 15) + " ~ " +
          padded(name, 15) + " launched successfully",
      true);
  children_.push_back(std::move(child));
  childEvent("Launched", children_.back());
}

void Community::poll() {
  for (auto it = children_.begin(); it != children_.end();) {
    bp::error_code ec;
    if (it->process.running(ec) && !ec) {
      ++it;
      continue;
    }
    say("   [" + number(it->number) + "] Process: " + padded(it->program, 15) + " has quit", true);
    if (it->is_db)
      std::cerr << "pAntler: the MOOSDB (" << it->moos_name << ") has died ("
                << describeExit(it->process.native_exit_code())
                << "); the other apps of the community have no database now" << std::endl;
    childEvent("Quit", *it);
    it = children_.erase(it);
  }
  if (launching_done_ && children_.empty() && !options_.stay_alive) {
    io_.stop();
    return;
  }
  poll_timer_.expires_after(kPollPeriod);
  poll_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) poll();
  });
}

void Community::signalChild(Child& child, int sig) {
  pid_t pid = child.process.id();
  if (pid <= 0) return;
  // With GentleKill the child leads its own group; signalling the group also reaches
  // whatever it started (an xterm's program, a shell script's children).
  if (config_.gentle_kill)
    ::kill(-pid, sig);
  else
    ::kill(pid, sig);
}

void Community::stopChild(Child& child) {
  signalChild(child, SIGTERM);
  auto deadline = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(config_.term_grace_period));
  bool killed = false;
  while (true) {
    bp::error_code ec;
    if (!child.process.running(ec) || ec) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      signalChild(child, SIGKILL);
      child.process.wait(ec);
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  say("Signalling " + child.program + (killed ? " [KILLED after grace period]" : " [OK]"));
  childEvent("Quit", child);
}

void Community::stopChildren() {
  // A launch still in progress belongs to the mission being stopped.
  ++launch_generation_;
  launch_timer_.cancel();
  launching_done_ = true;
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) stopChild(*it);
  children_.clear();
}

void Community::stopAll() {
  poll_timer_.cancel();
  say("|***** Shutdown *****|");
  stopChildren();
  say("All spawned processes shutdown.");
  say("That was the MOOS");
  io_.stop();
}
