#include "HostRecord.h"

#include <cmath>

#include "MBUtils.h"

HostRecord HostRecord::parse(const std::string& spec) {
  HostRecord r;
  for (const std::string& part : parseString(spec, ',')) {
    std::string value = stripBlankEnds(part);
    const std::string key = tolower(stripBlankEnds(biteString(value, '=')));
    value = stripBlankEnds(value);
    if (key == "community")
      r.community = value;
    else if (key == "hostip" || key == "host")
      r.hostip = value;
    else if (key == "port_db" || key == "port")
      r.port_db = value;
    else if (key == "port_udp")
      r.port_udp = value;
    else if (key == "pshare_iroutes")
      r.pshare_iroutes = value;
    else if (key == "hostip_alts")
      r.hostip_alts = value;
    else if (key == "timewarp" || key == "time_warp")
      r.timewarp = value;
    else if (key == "time")
      r.time = value;
    else if (key == "key")
      r.key = value;
    else if (key == "status")
      r.status = value;
    else if (key == "id")
      r.id = value;
  }
  return r;
}

bool HostRecord::complete() const {
  return !community.empty() && !hostip.empty() && !timewarp.empty() && !pshare_iroutes.empty();
}

bool HostRecord::sameHost(const HostRecord& o) const {
  return community == o.community && hostip == o.hostip && port_db == o.port_db &&
         port_udp == o.port_udp && pshare_iroutes == o.pshare_iroutes && timewarp == o.timewarp;
}

double HostRecord::warp() const {
  double w = 0;
  return setDoubleOnString(w, timewarp) ? w : 0;
}

std::string HostRecord::hostInfoSpec() const {
  return "community=" + community + ",hostip=" + hostip + ",port_db=" + port_db +
         ",port_udp=" + port_udp + ",pshare_iroutes=" + pshare_iroutes +
         ",hostip_alts=" + hostip_alts + ",timewarp=" + timewarp;
}

std::string HostRecord::pingSpec() const {
  return "community=" + community + ",hostip=" + hostip + ",port_db=" + port_db +
         ",port_udp=" + port_udp + ",pshare_iroutes=" + pshare_iroutes + ",timewarp=" + timewarp +
         ",time=" + time + ",key=" + key;
}

std::string HostRecord::ackSpec() const {
  return "community=" + community + ",hostip=" + hostip + ",port_db=" + port_db +
         ",port_udp=" + port_udp + ",pshare_iroutes=" + pshare_iroutes + ",timewarp=" + timewarp +
         ",status=" + status + ",key=" + key + ",id=" + id;
}

bool sameTimeWarp(const std::string& a, double b) {
  double w = 0;
  return setDoubleOnString(w, a) && std::fabs(w - b) < 1e-6;
}

std::string HostRecord::reportLines() const {
  return "     Community: " + community + "\n        HostIP: " + hostip +
         "\n   Port MOOSDB: " + port_db + "\n     Time Warp: " + timewarp +
         "\n       IRoutes: " + pshare_iroutes + "\n";
}
