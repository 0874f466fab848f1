#include "ValueText.h"

#include "MBUtils.h"

std::string doubleText(double value) { return doubleToStringX(value, 5); }

std::string valueText(const CMOOSMsg& msg) {
  if (msg.IsDouble()) return doubleText(msg.GetDouble());
  if (msg.IsBinary()) return "<binary " + uintToString(msg.GetBinaryDataSize()) + " bytes>";
  if (msg.IsString()) return "\"" + msg.GetString() + "\"";
  return kVirginText;
}

std::string timeText(double seconds) {
  return seconds < 0 ? std::string(kVirginText) : doubleToString(seconds, 2);
}
