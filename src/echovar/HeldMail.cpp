#include "HeldMail.h"

#include <algorithm>

void HeldMail::hold(EchoMail mail) {
  std::erase_if(m_mail, [&](const EchoMail& m) { return m.var == mail.var; });
  m_mail.push_back(std::move(mail));
}

std::vector<EchoMail> HeldMail::release() {
  std::vector<EchoMail> out;
  out.swap(m_mail);
  return out;
}
