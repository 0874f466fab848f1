#include "LockStepProtocol.h"

#include "MBUtils.h"

namespace lockstep {

std::string encodeDone(const Done& done) {
  std::string out = "period=" + doubleToStringX(done.period, 9);
  if (done.leave) out += ",leave";
  if (done.halt) out += ",halt";
  return out;
}

Done parseDone(const std::string& value) {
  Done d;
  for (const std::string& part : parseString(value, ',')) {
    std::string rest = stripBlankEnds(part);
    const std::string key = tolower(biteStringX(rest, '='));
    if (key == "period")
      setDoubleOnString(d.period, rest);
    else if (key == "leave")
      d.leave = true;
    else if (key == "halt")
      d.halt = true;
  }
  return d;
}

bool isLockStepVar(const std::string& key) { return key.rfind("LOCKSTEP_", 0) == 0; }

}  // namespace lockstep
