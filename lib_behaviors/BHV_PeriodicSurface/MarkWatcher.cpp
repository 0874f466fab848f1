#include "MarkWatcher.h"

#include <cstdio>

bool MarkWatcher::changed(const InfoBuffer& buffer) {
  if (m_var.empty()) return false;
  bool ok = false;
  std::string value = buffer.sQuery(m_var, ok);
  if (!ok) {
    const double number = buffer.dQuery(m_var, ok);
    if (!ok) return false;
    // Full precision, so that timestamps a fraction of a second apart differ.
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", number);
    value = text;
  }
  if (m_last == value) return false;
  m_last = value;
  return true;
}
