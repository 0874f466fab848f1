#include "MOOSDBProcess.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <stdexcept>

#include "WireTestClient.h"

namespace moos::test {

std::string writeTempFile(const std::string& text, const std::string& suffix) {
  std::string tmpl = "/tmp/moosivp-file-XXXXXX" + suffix;
  const int fd = mkstemps(tmpl.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  const ssize_t n = write(fd, text.data(), text.size());
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) throw std::runtime_error("short write to " + tmpl);
  return tmpl;
}

MOOSDBProcess::MOOSDBProcess(const std::vector<std::string>& extra_args,
                             const std::string& mission_text) {
  std::vector<std::string> args;
  if (!mission_text.empty()) {
    mission_path_ = writeTempFile(mission_text, ".moos");
    args.push_back(mission_path_);
  } else {
    args.push_back("/nonexistent/no-mission.moos");  // never pick up a stray Mission.moos
  }
  args.push_back("--moos_port=0");
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  process_ = std::make_unique<TestProcess>("MOOSDB", args);
  const std::string marker = "listening on port ";
  if (!process_->waitForOutput(marker, 10))
    throw std::runtime_error("MOOSDB did not start listening: " + process_->output() +
                             process_->errorOutput());
  const std::string out = process_->output();
  port_ = std::atoi(out.c_str() + out.find(marker) + marker.size());
}

MOOSDBProcess::~MOOSDBProcess() {
  process_.reset();
  if (!mission_path_.empty()) std::remove(mission_path_.c_str());
}

bool waitSubscribed(const MOOSDBProcess& db, const std::string& app, const std::string& var,
                    double timeout_s) {
  WireTestClient c(db.port());
  c.handshake("watch_" + app);
  c.registerVar("DB_RWSUMMARY");
  const std::regex subscribed("(^|,)" + app + "=([^&]*:)?" + var + "[:&]");
  auto mail = c.collect(
      [&](const CMOOSMsg& m) {
        return m.GetKey() == "DB_RWSUMMARY" && std::regex_search(m.GetString(), subscribed);
      },
      timeout_s);
  return !mail.empty() && mail.back().GetKey() == "DB_RWSUMMARY" &&
         std::regex_search(mail.back().GetString(), subscribed);
}

}  // namespace moos::test
