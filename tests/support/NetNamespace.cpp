#include "NetNamespace.h"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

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

}  // namespace moos::test
