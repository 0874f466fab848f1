// HostRecord: what a community tells others about itself (users guide ch. 55, 93, 94). The
// same comma-separated key=value fields travel in three variables, each with its own set:
//   PHI_HOST_INFO    community,hostip,port_db,port_udp,pshare_iroutes,hostip_alts,timewarp
//   NODE_BROKER_PING community,hostip,port_db,port_udp,pshare_iroutes,timewarp,time,key
//   NODE_BROKER_ACK  community,hostip,port_db,port_udp,pshare_iroutes,timewarp,status,key,id
// (field order as the original posts them). pshare_iroutes is an '&'-separated list of
// pShare input routes, the form pShare's own `route=` takes.
#pragma once

#include <string>

struct HostRecord {
  std::string community;
  std::string hostip;
  std::string port_db;
  std::string port_udp;
  std::string pshare_iroutes;
  std::string hostip_alts;
  std::string timewarp;
  std::string time;
  std::string key;
  std::string status;
  std::string id;

  // Unknown fields are ignored; the guide's older names (host, port, time_warp) are read too.
  static HostRecord parse(const std::string& spec);

  // The host information a broker needs: community, IP, time warp and pShare input routes.
  bool complete() const;
  // Same community, address, ports, routes and warp (the fields that make a connection).
  bool sameHost(const HostRecord& other) const;
  // The time warp as a number (0 when missing or not numeric).
  double warp() const;

  std::string hostInfoSpec() const;
  std::string pingSpec() const;
  std::string ackSpec() const;
  // The lines both brokers' appcasts give their own node, right-aligned labels as the
  // original's: "     Community: abe\n        HostIP: ...\n   Port MOOSDB: ...\n" then
  // "     Time Warp: ...\n       IRoutes: ...\n".
  std::string reportLines() const;
};

// Time warps are compared as numbers so "10" and "10.0" agree.
bool sameTimeWarp(const std::string& a, double b);
