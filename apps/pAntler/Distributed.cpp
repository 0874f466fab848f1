#include "Distributed.h"

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>

#include "DistributedAntler.h"

namespace {

bool isStatus(const CMOOSMsg& msg) { return msg.GetKey() == kAntlerStatusVar && msg.IsString(); }

}  // namespace

PrimaryLink::PrimaryLink(Community& community, const MissionFile& mission,
                         const std::vector<std::string>& filter,
                         CommunityOptions::Verbosity verbosity)
    : community_(community),
      mission_value_(thinnedMissionFile(filter, mission.validLines())),
      chatty_(verbosity == CommunityOptions::Verbosity::Normal),
      show_remote_(verbosity != CommunityOptions::Verbosity::Quiet) {
  if (auto host = mission.global("ServerHost"); host && !host->empty()) host_ = *host;
  else host_ = "localhost";
  if (auto port = mission.globalDouble("ServerPort"); port && *port > 0)
    port_ = static_cast<int>(*port);
}

PrimaryLink::~PrimaryLink() { client_.Close(); }

void PrimaryLink::start() {
  // The callbacks run on the comms thread; the work is done on the community's loop so
  // printing and publishing never race with launching.
  client_.SetOnConnectCallBack([this] {
    community_.post([this] {
      client_.Notify(kMissionFileVar, mission_value_);
      if (chatty_) {
        std::cout << "|***** Propagate *****|" << std::endl;
        std::cout << "Monarch published thinned mission file [" << mission_value_.size()
                  << " bytes]" << std::endl;
      }
    });
  });
  client_.SetOnMailCallBack([this] {
    community_.post([this] {
      MOOSMSG_LIST mail;
      client_.Fetch(mail);
      for (const CMOOSMsg& msg : mail)
        if (isStatus(msg))
          if (auto line = remoteStatusLine(msg.GetString()); line && show_remote_)
            std::cout << *line << std::endl;
    });
  });
  client_.Register(kAntlerStatusVar, 0);
  MOOSClientOptions options;
  options.host = host_;
  options.port = port_;
  options.name = antlerClientName("");
  options.quiet = !chatty_;
  client_.Run(options);
}

namespace {

class Drone {
 public:
  Drone(const AntlerCommandLine& cl, CommunityOptions options)
      : name_(cl.antler_name),
        where_(cl.db_host + ":" + cl.db_port),
        port_text_(cl.db_port),
        chatty_(options.verbosity == CommunityOptions::Verbosity::Normal) {
    options.stay_alive = true;
    options.select = [](const AntlerLaunch&) { return false; };  // nothing before a mission
    options.on_child_event = [this](const std::string& action, const std::string& program) {
      client_.Notify(kAntlerStatusVar, antlerStatus(action, program, name_));
    };
    community_.emplace(AntlerConfig{}, std::move(options));
    client_options_.host = cl.db_host;
    client_options_.port = std::atoi(cl.db_port.c_str());
    client_options_.name = antlerClientName(name_);
    client_options_.quiet = !chatty_;
  }
  ~Drone() { client_.Close(); }

  int run() {
    if (client_options_.port <= 0) {
      std::cout << "pAntler: DBPORT must be a port number, not \"" << port_text_ << "\""
                << std::endl;
      return 255;
    }
    std::cout << "This is headless Antler called \"" << name_ << "\"" << std::endl;
    announceWait();
    client_.SetOnMailCallBack([this] { community_->post([this] { readMail(); }); });
    client_.SetOnDisconnectCallBack([this] { community_->post([this] { lostDB(); }); });
    client_.Register(kMissionFileVar, 0);
    client_.Run(client_options_);
    return community_->run();
  }

 private:
  void announceWait() {
    std::cout << "Waiting for mission file from " << where_ << std::endl;
    std::cout << "Speak to me Monarch...." << std::endl;
  }

  void readMail() {
    MOOSMSG_LIST mail;
    client_.Fetch(mail);
    for (const CMOOSMsg& msg : mail) {
      if (msg.GetKey() != kMissionFileVar || !msg.IsString()) continue;
      // Re-subscribing after a reconnect makes the DB hand back the value it already
      // sent; only a new publication (another time stamp or text) is a new mission.
      if (msg.GetString() == last_value_ && msg.GetTime() == last_time_) continue;
      last_value_ = msg.GetString();
      last_time_ = msg.GetTime();
      startMission(msg.GetString());
    }
  }

  void startMission(const std::string& value) {
    community_->stopChildren();
    ReceivedMission received = parseMissionFile(value);
    growFilter(filter_, received.filter);
    std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    const std::string file = runtimeMissionName(local);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << received.text;
    if (!out.flush()) {
      std::cout << "pAntler: cannot write " << file << std::endl;
      return;
    }
    out.close();
    std::optional<AntlerConfig> config =
        AntlerConfig::fromMission(MissionFile::fromString(received.text, file));
    if (!config) {
      std::cout << "error reading antler config block from mission file" << std::endl;
      return;
    }
    for (const std::string& p : config->problems) std::cerr << p << std::endl;
    kill_on_db_disconnect_ = config->kill_on_db_disconnect;
    running_ = true;
    if (chatty_) std::cout << "|****** Launch ******|" << std::endl;
    const bool distributed = config->enable_distributed;
    community_->relaunch(
        std::move(*config),
        [distributed, name = name_, filter = filter_](const AntlerLaunch& launch) {
          return droneLaunches(launch, distributed, name, filter);
        },
        file);
  }

  void lostDB() {
    if (!running_) return;
    if (!kill_on_db_disconnect_) {
      std::cout << "pAntler: lost the MOOSDB at " << where_
                << "; KillOnDBDisconnect = false, the mission keeps running" << std::endl;
      return;
    }
    std::cout << "pAntler: lost the MOOSDB at " << where_ << "; stopping the mission" << std::endl;
    community_->stopChildren();
    running_ = false;
    announceWait();
  }

  std::string name_;
  std::string where_;
  std::string port_text_;
  bool chatty_;
  std::vector<std::string> filter_;
  std::string last_value_;
  double last_time_ = -1;
  bool running_ = false;
  bool kill_on_db_disconnect_ = true;
  MOOSClientOptions client_options_;
  MOOSAsyncCommClient client_;
  std::optional<Community> community_;  // built in the constructor, from the completed options
};

}  // namespace

int runDrone(const AntlerCommandLine& cl, CommunityOptions options) {
  Drone drone(cl, std::move(options));
  return drone.run();
}
