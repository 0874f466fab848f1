// Mail held while pEchoVar's conditions are unmet (users guide 57.2.4): only the latest
// message per variable is kept, so memory stays bounded, and they come back out in the order
// those latest messages arrived (FOO apples, pears, grapes, then DEGREES=30: only grapes).
#pragma once

#include <string>
#include <vector>

#include "LogicValue.h"

struct EchoMail {
  std::string var;
  LogicValue value;
};

class HeldMail {
 public:
  void hold(EchoMail mail);
  // Everything held, oldest first, and the store emptied.
  std::vector<EchoMail> release();
  size_t size() const { return m_mail.size(); }

 private:
  std::vector<EchoMail> m_mail;
};
