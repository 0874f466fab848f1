// pHostInfo's choice of the host IP address (users guide ch. 55). The original parses the
// output of ifconfig / networksetup written to temporary files; here the kernel's interface
// list (getifaddrs) is read directly, and the choice is a pure function of that list so it is
// tested with made-up interfaces.
#pragma once

#include <string>
#include <vector>

struct NetInterface {
  std::string name;  // eth0, enp0s3, wlan0, usb0, veth1...
  std::string ipv4;
};

struct HostIPOptions {
  std::string default_hostip = "localhost";  // when nothing is found
  std::string force_hostip;                  // default_hostip_force / --HOSTIP
  std::string prefer_interface;              // eth0, wlan0, wifi, usb0...
};

struct HostIPResult {
  std::string ip;                // PHI_HOST_IP
  std::vector<std::string> all;  // PHI_HOST_IP_ALL, best first
  std::string verbose;           // PHI_HOST_IP_VERBOSE: LABEL=IP,...
  bool forced = false;
  bool defaulted = false;
};

// The IPv4 addresses of the machine's interfaces that are up, loopback excluded.
std::vector<NetInterface> systemInterfaces();

// Ethernet is preferred to wifi to USB to anything else (guide 55.4.1), unless
// prefer_interface names an interface (or "wifi"); a forced address wins over all.
HostIPResult chooseHostIP(const std::vector<NetInterface>& interfaces, const HostIPOptions& opts);

// "LINUX_ETHERNET", "LINUX_WIFI", "LINUX_USB", else "LINUX_" + the upper-case name.
std::string interfaceLabel(const std::string& name);
