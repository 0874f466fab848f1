#include "YlogFormat.h"

#include <algorithm>
#include <cstdio>

namespace {

void appendCell(std::string& out, const std::string& text, size_t width) {
  out.append(text);
  if (text.size() < width) out.append(width - text.size(), ' ');
  out.push_back(' ');
}

}  // namespace

void appendYlogEntry(std::string& out, double time_since_start, const CMOOSMsg& msg) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.7g", time_since_start);
  appendCell(out, buf, 10);
  appendCell(out, msg.GetKey(), 20);
  appendCell(out, msg.GetSource(), 20);
  std::string value;
  if (msg.IsDouble()) {
    std::snprintf(buf, sizeof(buf), "%.7g", msg.GetDouble());
    value = buf;
  } else if (msg.IsString()) {
    value = msg.GetString();
    value.erase(std::remove(value.begin(), value.end(), '\n'), value.end());
  } else {
    value = msg.GetAsString();
  }
  appendCell(out, value, 20);
  out.push_back('\n');
}
