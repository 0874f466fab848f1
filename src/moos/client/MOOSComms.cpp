#include "MOOSComms.h"

bool MOOSComms::Notify(const std::string& var, double value, double time) {
  return Notify(var, value, std::string(), time);
}

bool MOOSComms::Notify(const std::string& var, double value, const std::string& source_aux,
                       double time) {
  CMOOSMsg msg(MOOS_NOTIFY, var, value, time);
  msg.SetSourceAux(source_aux);
  return Post(msg);
}

bool MOOSComms::Notify(const std::string& var, const std::string& value, double time) {
  return Notify(var, value, std::string(), time);
}

bool MOOSComms::Notify(const std::string& var, const std::string& value,
                       const std::string& source_aux, double time) {
  CMOOSMsg msg(MOOS_NOTIFY, var, value, time);
  msg.SetSourceAux(source_aux);
  return Post(msg);
}

bool MOOSComms::Notify(const std::string& var, const char* value, double time) {
  return Notify(var, std::string(value ? value : ""), std::string(), time);
}

bool MOOSComms::Notify(const std::string& var, const char* value, const std::string& source_aux,
                       double time) {
  return Notify(var, std::string(value ? value : ""), source_aux, time);
}

bool MOOSComms::Notify(const std::string& var, const void* data, size_t size, double time) {
  return Notify(var, data, size, std::string(), time);
}

bool MOOSComms::Notify(const std::string& var, const void* data, size_t size,
                       const std::string& source_aux, double time) {
  if (data == nullptr || size == 0) return false;
  CMOOSMsg msg(MOOS_NOTIFY, var, data, size, time);
  msg.SetSourceAux(source_aux);
  return Post(msg);
}

bool MOOSComms::Notify(const std::string& var, const std::vector<unsigned char>& data,
                       double time) {
  return Notify(var, data.data(), data.size(), std::string(), time);
}

bool MOOSComms::Notify(const std::string& var, const std::vector<unsigned char>& data,
                       const std::string& source_aux, double time) {
  return Notify(var, data.data(), data.size(), source_aux, time);
}
