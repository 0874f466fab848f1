#include "LockStepDriver.h"

#include <algorithm>
#include <stdexcept>

#include "LockStepProtocol.h"
#include "MBUtils.h"

namespace moos::test {

LockStepDriver::LockStepDriver(int port, const std::string& name, double period,
                               const std::vector<std::string>& vars)
    : client_(port), period_(period) {
  const CMOOSMsg welcome = client_.handshake(name);
  if (welcome.GetMsgType() != MOOS_WELCOME) throw std::runtime_error("no welcome for " + name);
  std::vector<CMOOSMsg> first{client_.makeNotify(lockstep::kJoinVar, period)};
  for (const std::string& v : vars) {
    CMOOSMsg reg(MOOS_REGISTER, v, 0.0, 0.0);
    reg.m_sSrc = name;
    first.push_back(reg);
  }
  client_.send(first);
}

std::optional<double> LockStepDriver::nextTick(double timeout_s) {
  auto isTick = [](const CMOOSMsg& m) { return m.GetKey() == lockstep::kTickVar; };
  // What came after the last tick, in the same packet, belongs to this one.
  std::vector<CMOOSMsg> got = std::move(carry_);
  carry_.clear();
  if (std::none_of(got.begin(), got.end(), isTick)) {
    std::vector<CMOOSMsg> more = client_.collect(isTick, timeout_s);
    got.insert(got.end(), more.begin(), more.end());
  }
  std::optional<double> tick;
  for (CMOOSMsg& m : got) {
    if (tick)
      carry_.push_back(std::move(m));
    else if (isTick(m))
      tick = m.GetDouble();
    else
      mail_.push_back(std::move(m));
  }
  if (tick) now_ = *tick;
  return tick;
}

void LockStepDriver::post(const std::string& key, double value) {
  CMOOSMsg m = client_.makeNotify(key, value);
  m.m_dfTime = now_;
  client_.send({m});
}

void LockStepDriver::post(const std::string& key, const std::string& value) {
  CMOOSMsg m = client_.makeNotify(key, value);
  m.m_dfTime = now_;
  client_.send({m});
}

void LockStepDriver::done(const std::string& extra) {
  client_.send(
      {client_.makeNotify(lockstep::kDoneVar, "period=" + doubleToStringX(period_, 9) + extra)});
}

std::optional<CMOOSMsg> LockStepDriver::runUntil(const std::string& var, int max_ticks,
                                                 double timeout_s) {
  for (int i = 0; i < max_ticks; ++i) {
    const size_t seen = mail_.size();
    if (!nextTick(timeout_s)) return std::nullopt;
    for (size_t k = seen; k < mail_.size(); ++k)
      if (mail_[k].GetKey() == var) return mail_[k];
    done();
  }
  return std::nullopt;
}

std::vector<CMOOSMsg> LockStepDriver::mailOn(const std::string& var) const {
  std::vector<CMOOSMsg> out;
  for (const CMOOSMsg& m : mail_)
    if (m.GetKey() == var) out.push_back(m);
  return out;
}

}  // namespace moos::test
