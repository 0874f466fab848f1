// A network namespace of the test's own, for what crosses a network or needs fixed ports:
// one with multicast routed on lo (several MOOS communities on one "host"), or two joined by
// a veth pair ("different hosts"). Named moosivp-<tag>-<pid>, so parallel tests never meet.
//
//   if (auto why = NetNamespace::unavailable(); !why.empty()) skip(why);
//   NetNamespace ns("berta");
//   TestProcess p("/bin/ip", {"netns", "exec", ns.name(), "uPokeDB", ...});
//
// Namespaces need root (CI runs as root); the destructor deletes the namespace, and with it
// the veth ends inside it.
#pragma once

#include <string>

namespace moos::test {

class NetNamespace {
 public:
  // Creates moosivp-<tag>-<pid> with lo up and multicast on. With `multicast_on_lo` the
  // namespace routes 224.0.0.0/4 to lo (one host); without, link() adds the route on eth0.
  // Throws std::runtime_error if an `ip` command fails.
  explicit NetNamespace(const std::string& tag, bool multicast_on_lo = true);
  ~NetNamespace();
  NetNamespace(const NetNamespace&) = delete;
  NetNamespace& operator=(const NetNamespace&) = delete;

  const std::string& name() const { return name_; }

  // Joins a and b with a veth pair, each end named eth0 with its /24 address (the addresses
  // exist only inside the namespaces), multicast routed over it.
  static void link(NetNamespace& a, const std::string& ip_a, NetNamespace& b,
                   const std::string& ip_b);

  // Why namespaces cannot be made here ("" when they can).
  static std::string unavailable();

  // Moves the calling thread into the namespace until destroyed: sockets opened and
  // processes started meanwhile belong to it.
  class Inside {
   public:
    explicit Inside(const NetNamespace* ns);  // nullptr: stays where it is
    ~Inside();
    Inside(const Inside&) = delete;
    Inside& operator=(const Inside&) = delete;

   private:
    int home_ = -1;
  };

 private:
  std::string name_;
};

// Runs a shell command; throws with its output if it fails.
void runCommand(const std::string& command);

// Runs a shell command; throws with its output if it fails.
void runCommand(const std::string& command);

}  // namespace moos::test
