#include "MOOSMsg.h"

#include <cmath>
#include <cstdio>

#include "MOOSTime.h"

CMOOSMsg::CMOOSMsg(char msg_type, const std::string& key, double value, double time)
    : m_cMsgType(msg_type),
      m_cDataType(MOOS_DOUBLE),
      m_sKey(key),
      m_dfTime(time < 0 ? MOOSTime() : time),
      m_dfVal(value) {}

CMOOSMsg::CMOOSMsg(char msg_type, const std::string& key, const std::string& value, double time)
    : m_cMsgType(msg_type),
      m_cDataType(MOOS_STRING),
      m_sKey(key),
      m_dfTime(time < 0 ? MOOSTime() : time),
      m_sVal(value) {}

CMOOSMsg::CMOOSMsg(char msg_type, const std::string& key, const void* data, size_t size,
                   double time)
    : m_cMsgType(msg_type),
      m_cDataType(MOOS_BINARY_STRING),
      m_sKey(key),
      m_dfTime(time < 0 ? MOOSTime() : time),
      m_sVal(static_cast<const char*>(data), size) {}

bool CMOOSMsg::IsSkewed(double now, double* skew) const {
  double diff = m_dfTime - now;
  if (skew) *skew = diff;
  return std::fabs(diff) > MOOS_SKEW_TOLERANCE;
}

std::string CMOOSMsg::GetAsString(int field_width, int precision) const {
  if (IsBinary()) return "<" + std::to_string(m_sVal.size()) + " bytes>";
  if (IsString()) return m_sVal;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%-*.*g", field_width, precision + 1, m_dfVal);
  std::string s = buf;
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
