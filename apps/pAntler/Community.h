// The running community: launches the Run lines one by one, watches the children, and on
// SIGINT/SIGTERM/SIGQUIT stops every child it started (SIGTERM, SIGKILL after a grace
// period), most recently launched first (essentials.md §3.5, §3.6). A headless drone
// (§3.7) keeps one Community for its whole life and hands it each new mission.
#pragma once

#include <functional>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/process/v2/process.hpp>
#include <string>
#include <vector>

#include "AntlerConfig.h"

struct CommunityOptions {
  enum class Verbosity { Quiet, Terse, Normal };
  Verbosity verbosity = Verbosity::Normal;
  std::string mission_file;         // what the children get
  // Which Run lines to launch; unset = all.
  std::function<bool(const AntlerLaunch&)> select;
  // A drone runs until a signal, with or without children.
  bool stay_alive = false;
  // "Launched" / "Quit" and the program as its Run line names it, on the loop thread.
  std::function<void(const std::string& action, const std::string& program)> on_child_event;
  // After the last Run line has been handled (the primary then connects to its DB).
  std::function<void()> on_launching_done;
  std::string own_dir;              // pAntler's folder, searched before PATH
  std::string path_env;
  bool have_display = false;  // NewConsole needs X; headless runs ignore it
};

class Community {
 public:
  Community(AntlerConfig config, CommunityOptions options);
  // Runs until every child has exited or a signal has stopped them. Returns the exit status.
  int run();

  // Runs `fn` on the loop thread; safe from any thread (comms callbacks).
  void post(std::function<void()> fn);
  // Loop thread only. Stops the current children (most recent first) and keeps running.
  void stopChildren();
  // Loop thread only. Stops the current children, then launches the Run lines of `config`.
  void relaunch(AntlerConfig config, std::function<bool(const AntlerLaunch&)> select,
                std::string mission_file);

 private:
  struct Child {
    int number = 0;
    std::string program;  // as the Run line names it, for messages
    std::string moos_name;
    bool is_db = false;
    boost::process::v2::process process;
  };

  void launchNext(unsigned generation);
  void scheduleLaunch();
  void start(const AntlerLaunch& launch);
  void poll();
  void stopAll();
  void stopChild(Child& child);
  void signalChild(Child& child, int sig);
  void childEvent(const char* action, const Child& child);
  void say(const std::string& line, bool terse_too = false);

  AntlerConfig config_;
  CommunityOptions options_;
  boost::asio::io_context io_;
  boost::asio::signal_set signals_;
  boost::asio::steady_timer launch_timer_;
  boost::asio::steady_timer poll_timer_;
  std::vector<Child> children_;  // alive, in launch order
  size_t next_launch_ = 0;
  // Bumped by relaunch so a launch step already queued for the old mission does nothing.
  unsigned launch_generation_ = 0;
  bool launching_done_ = false;
  int launch_counter_ = 0;  // also staggers xterm windows
};
