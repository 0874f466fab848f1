// What the small apps' integration tests share: a mission file pointing at a test's own
// MOOSDB (its port, a community, a time warp, no terminal reports) with the app blocks a test
// gives, and an observer that keeps every message on the variables it registered.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "MOOSDBProcess.h"
#include "MOOSMsg.h"
#include "WireTestClient.h"

namespace moos::test {

// Removed when the test ends.
struct LiveMission {
  LiveMission(const MOOSDBProcess& db, double warp, const std::string& blocks);
  ~LiveMission();
  LiveMission(const LiveMission&) = delete;
  LiveMission& operator=(const LiveMission&) = delete;
  std::string path;
};

class Observer {
 public:
  Observer(int port, const std::string& name, const std::vector<std::string>& vars);
  // Reads mail until `done` holds or `timeout_s` (real seconds) pass; true if it held.
  bool waitFor(const std::function<bool()>& done, double timeout_s);
  bool waitForValue(const std::string& var, const std::string& value, double timeout_s);
  // Every message received on `var`, in arrival order.
  std::vector<CMOOSMsg> on(const std::string& var) const;
  // The latest value as text (a number without trailing zeros), "" if none came.
  std::string latest(const std::string& var) const;
  WireTestClient& client() { return m_client; }

 private:
  WireTestClient m_client;
  std::vector<CMOOSMsg> m_mail;
};

}  // namespace moos::test
