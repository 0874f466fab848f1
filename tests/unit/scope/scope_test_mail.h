// Builders for the mail that the scope tests hand to the model.
#pragma once

#include <string>

#include "MOOSMsg.h"

inline CMOOSMsg mailString(const std::string& var, const std::string& value,
                           const std::string& src = "pApp", double time = 100,
                           const std::string& community = "alpha") {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(src);
  m.m_sOriginatingCommunity = community;
  return m;
}

inline CMOOSMsg mailDouble(const std::string& var, double value, const std::string& src = "pApp",
                           double time = 100, const std::string& community = "alpha") {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(src);
  m.m_sOriginatingCommunity = community;
  return m;
}
