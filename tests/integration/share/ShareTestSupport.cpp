#include "ShareTestSupport.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "MOOSMsg.h"

namespace moos::test {

int freeUdpPort() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    if (fd >= 0) close(fd);
    throw std::runtime_error("no free UDP port");
  }
  close(fd);
  return ntohs(a.sin_port);
}

ShareCommunity::ShareCommunity(const std::string& community, const std::string& pshare_block,
                               const NetNamespace* ns, const std::vector<std::string>& pshare_args)
    : ns_(ns) {
  NetNamespace::Inside inside(ns);
  db_ = std::make_unique<MOOSDBProcess>(std::vector<std::string>{},
                                        "Community = " + community + "\n");
  mission_path_ = writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db_->port()) +
          "\nCommunity = " + community + "\nTERM_REPORTING = false\n\nProcessConfig = pShare\n{\n" +
          pshare_block + "}\n",
      ".moos");
  std::vector<std::string> args{mission_path_};
  args.insert(args.end(), pshare_args.begin(), pshare_args.end());
  pshare_ = std::make_unique<TestProcess>("pShare", args);
  client_ = newClient("uTester");
}

ShareCommunity::~ShareCommunity() {
  client_.reset();
  pshare_.reset();
  db_.reset();
  std::remove(mission_path_.c_str());
}

std::unique_ptr<WireTestClient> ShareCommunity::newClient(const std::string& name) {
  NetNamespace::Inside inside(ns_);
  auto c = std::make_unique<WireTestClient>(db_->port());
  c->handshake(name);
  return c;
}

bool ShareCommunity::waitReady(const std::string& output_part, const std::string& input_part,
                               double timeout_s) {
  auto watch = newClient("uReady");
  watch->registerVar("PSHARE_OUTPUT_SUMMARY");
  watch->registerVar("PSHARE_INPUT_SUMMARY");
  bool out_ok = false, in_ok = false;
  watch->collect(
      [&](const CMOOSMsg& m) {
        if (m.GetKey() == "PSHARE_OUTPUT_SUMMARY")
          out_ok = m.GetString().find(output_part) != std::string::npos;
        if (m.GetKey() == "PSHARE_INPUT_SUMMARY")
          in_ok = m.GetString().find(input_part) != std::string::npos;
        return out_ok && in_ok;
      },
      timeout_s);
  return out_ok && in_ok;
}

ShareHubProcess::ShareHubProcess() {
  process_ = std::make_unique<TestProcess>("pShareHub", std::vector<std::string>{"--port=0"});
  const std::string marker = "pShareHub listening on 127.0.0.1:";
  if (!process_->waitForOutput(marker, 10))
    throw std::runtime_error("pShareHub did not start: " + process_->errorOutput());
  const std::string out = process_->output();
  port_ = std::atoi(out.c_str() + out.find(marker) + marker.size());
}

}  // namespace moos::test
