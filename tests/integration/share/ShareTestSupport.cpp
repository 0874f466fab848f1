#include "ShareTestSupport.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "MOOSMsg.h"

namespace moos::test {

void runCommand(const std::string& command) {
  const std::string full = command + " 2>&1";
  FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  if (pclose(pipe) != 0) throw std::runtime_error("failed: " + command + ": " + out);
}

std::string NetNamespace::unavailable() {
  if (geteuid() != 0) return "not root: network namespaces need root (CI runs as root)";
  if (std::system("ip netns list > /dev/null 2>&1") != 0)
    return "'ip netns' does not work here (is iproute2 installed?)";
  return "";
}

NetNamespace::NetNamespace(const std::string& tag, bool multicast_on_lo)
    : name_("moosivp-" + tag + "-" + std::to_string(getpid())) {
  runCommand("ip netns add " + name_);
  try {
    runCommand("ip -n " + name_ + " link set lo up");
    runCommand("ip -n " + name_ + " link set lo multicast on");
    if (multicast_on_lo) runCommand("ip -n " + name_ + " route add 224.0.0.0/4 dev lo");
  } catch (...) {
    std::system(("ip netns del " + name_ + " > /dev/null 2>&1").c_str());
    throw;
  }
}

NetNamespace::~NetNamespace() {
  // Deleting the namespace also removes the veth end inside it, and so the pair.
  if (std::system(("ip netns del " + name_ + " > /dev/null 2>&1").c_str()) != 0)
    std::fprintf(stderr, "could not delete network namespace %s\n", name_.c_str());
}

void NetNamespace::link(NetNamespace& a, const std::string& ip_a, NetNamespace& b,
                        const std::string& ip_b) {
  // Made in the root namespace under names unique to this process, then moved and renamed.
  const std::string pid = std::to_string(getpid());
  const std::string end_a = "psa" + pid, end_b = "psb" + pid;
  runCommand("ip link add " + end_a + " type veth peer name " + end_b);
  runCommand("ip link set " + end_a + " netns " + a.name());
  runCommand("ip link set " + end_b + " netns " + b.name());
  for (auto [ns, end, ip] : {std::tuple{&a, end_a, ip_a}, std::tuple{&b, end_b, ip_b}}) {
    const std::string in = "ip -n " + ns->name() + " ";
    runCommand(in + "link set " + end + " name eth0");
    runCommand(in + "addr add " + ip + "/24 dev eth0");
    runCommand(in + "link set eth0 multicast on");
    runCommand(in + "link set eth0 up");
    runCommand(in + "route add 224.0.0.0/4 dev eth0");
  }
}

NetNamespace::Inside::Inside(const NetNamespace* ns) {
  if (!ns) return;
  home_ = open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  const int fd = open(("/var/run/netns/" + ns->name()).c_str(), O_RDONLY | O_CLOEXEC);
  if (home_ < 0 || fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    if (fd >= 0) close(fd);
    throw std::runtime_error("cannot enter network namespace " + ns->name());
  }
  close(fd);
}

NetNamespace::Inside::~Inside() {
  if (home_ < 0) return;
  if (setns(home_, CLONE_NEWNET) != 0) std::fprintf(stderr, "cannot leave network namespace\n");
  close(home_);
}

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
