#include "ValueText.h"

#include "MBUtils.h"

std::string doubleText(double value) { return doubleToStringX(value, 5); }

std::string valueText(const CMOOSMsg& msg) {
  if (msg.IsDouble()) return doubleText(msg.GetDouble());
  if (msg.IsBinary()) return "<binary " + uintToString(msg.GetBinaryDataSize()) + " bytes>";
  if (msg.IsString()) return "\"" + printableText(msg.GetString()) + "\"";
  return kVirginText;
}

std::string timeText(double seconds) {
  return seconds < 0 ? std::string(kVirginText) : doubleToString(seconds, 2);
}

std::string printableText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (static_cast<unsigned char>(c) < ' ' || c == 127)
      out += '?';
    else
      out += c;
  }
  return out;
}
