#include "LockStepInbox.h"

#include "LockStepProtocol.h"

void LockStepInbox::add(MOOSMSG_LIST& fetched) { held_.splice(held_.end(), fetched); }

std::optional<double> LockStepInbox::takeTick(MOOSMSG_LIST& mail) {
  for (auto it = held_.begin(); it != held_.end(); ++it) {
    if (it->GetKey() != lockstep::kTickVar) continue;
    const double t = it->GetDouble();
    mail.splice(mail.end(), held_, held_.begin(), it);
    held_.erase(held_.begin());  // the tick itself
    return t;
  }
  return std::nullopt;
}
