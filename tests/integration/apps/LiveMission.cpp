#include "LiveMission.h"

#include <chrono>
#include <cstdio>

#include "MBUtils.h"

namespace moos::test {

LiveMission::LiveMission(const MOOSDBProcess& db, double warp, const std::string& blocks)
    : path(writeTempFile("ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
                             "\nCommunity = alpha\nMOOSTimeWarp = " + std::to_string(warp) +
                             "\nTERM_REPORTING = false\n\n" + blocks,
                         ".moos")) {}

LiveMission::~LiveMission() { std::remove(path.c_str()); }

Observer::Observer(int port, const std::string& name, const std::vector<std::string>& vars)
    : m_client(port) {
  m_client.handshake(name);
  for (const std::string& v : vars) m_client.registerVar(v);
}

bool Observer::waitFor(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    if (auto packet = m_client.receivePacket(0.1))
      for (const CMOOSMsg& m : *packet)
        if (!m.IsType(MOOS_TIMING)) m_mail.push_back(m);
  }
  return true;
}

bool Observer::waitForValue(const std::string& var, const std::string& value, double timeout_s) {
  return waitFor([&] { return latest(var) == value; }, timeout_s);
}

std::vector<CMOOSMsg> Observer::on(const std::string& var) const {
  std::vector<CMOOSMsg> out;
  for (const CMOOSMsg& m : m_mail)
    if (m.GetKey() == var) out.push_back(m);
  return out;
}

std::string Observer::latest(const std::string& var) const {
  for (auto it = m_mail.rbegin(); it != m_mail.rend(); ++it)
    if (it->GetKey() == var)
      return it->IsDouble() ? doubleToStringX(it->GetDouble(), 6) : it->GetString();
  return "";
}

}  // namespace moos::test
