// The running community: launches the Run lines one by one, watches the children, and on
// SIGINT/SIGTERM/SIGQUIT stops every child it started (SIGTERM, SIGKILL after a grace
// period), most recently launched first (essentials.md §3.5, §3.6).
#pragma once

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
  std::vector<std::string> filter;  // MOOS names to launch; empty = all
  std::string own_dir;              // pAntler's folder, searched before PATH
  std::string path_env;
  bool have_display = false;  // NewConsole needs X; headless runs ignore it
};

class Community {
 public:
  Community(AntlerConfig config, CommunityOptions options);
  // Runs until every child has exited or a signal has stopped them. Returns the exit status.
  int run();

 private:
  struct Child {
    int number = 0;
    std::string program;  // as the Run line names it, for messages
    std::string moos_name;
    bool is_db = false;
    boost::process::v2::process process;
  };

  void launchNext();
  void start(const AntlerLaunch& launch);
  void poll();
  void stopAll();
  void stopChild(Child& child);
  void signalChild(Child& child, int sig);
  bool wanted(const AntlerLaunch& launch) const;
  void say(const std::string& line, bool terse_too = false);

  AntlerConfig config_;
  CommunityOptions options_;
  boost::asio::io_context io_;
  boost::asio::signal_set signals_;
  boost::asio::steady_timer launch_timer_;
  boost::asio::steady_timer poll_timer_;
  std::vector<Child> children_;  // alive, in launch order
  size_t next_launch_ = 0;
  bool launching_done_ = false;
  int launch_counter_ = 0;  // also staggers xterm windows
};
