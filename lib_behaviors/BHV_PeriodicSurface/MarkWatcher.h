// Change detection on a mark variable (guide ch. 28.2.2): each iteration its value is
// compared with the last known one.
#pragma once

#include <optional>
#include <string>

#include "InfoBuffer.h"

class MarkWatcher {
 public:
  explicit MarkWatcher(std::string var = "") : m_var(std::move(var)) {}
  const std::string& var() const { return m_var; }

  // True when the buffer holds a value (string or number) other than the last one seen.
  // The first value ever seen counts as a change: in the Delta mission the first fix
  // arrives only once the vehicle waits at the surface. An unset name never changes.
  bool changed(const InfoBuffer& buffer);

 private:
  std::string m_var;
  std::optional<std::string> m_last;
};
