#include "LogFolderName.h"

#include <cstdio>

std::string logTimeStamp(std::time_t when, bool utc) {
  std::tm t{};
  if (utc)
    gmtime_r(&when, &t);
  else
    localtime_r(&when, &t);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "_%d_%d_%d_____%02d_%02d_%02d", t.tm_mday, t.tm_mon + 1,
                t.tm_year + 1900, t.tm_hour, t.tm_min, t.tm_sec);
  return buf;
}

std::string logRootName(const std::string& stem, bool time_stamp, std::time_t when, bool utc) {
  return time_stamp ? stem + logTimeStamp(when, utc) : stem;
}
