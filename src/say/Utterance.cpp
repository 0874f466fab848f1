#include "Utterance.h"

#include "MBUtils.h"

std::optional<Utterance> Utterance::parse(const std::string& request, std::string& why) {
  Utterance u;
  u.request = stripBlankEnds(request);
  if (u.request.empty()) return why = "empty utterance", std::nullopt;
  if (u.request.find('=') == std::string::npos) {
    u.text = u.request;
    return u;
  }
  // Split at commas outside braces: the text in say={...} may hold commas.
  std::string part;
  int depth = 0;
  auto take = [&]() -> bool {
    std::string value = stripBlankEnds(part);
    part.clear();
    if (value.empty()) return true;
    const std::string key = tolower(stripBlankEnds(biteString(value, '=')));
    value = stripBlankEnds(value);
    if (value.size() >= 2 && value.front() == '{' && value.back() == '}')
      value = stripBlankEnds(value.substr(1, value.size() - 2));
    if (key == "say")
      u.text = value;
    else if (key == "file")
      u.file = value;
    else if (key == "voice")
      u.voice = value;
    else if (key == "source")
      u.source = value;
    else if (key == "priority") {
      if (tolower(value) == "top")
        u.top = true;
      else if (!setDoubleOnString(u.priority, value))
        return why = "priority must be a number or top: " + value, false;
    } else if (key == "rate") {
      double r = 0;
      if (!setPosDoubleOnString(r, value))
        return why = "rate must be a number > 0: " + value, false;
      u.rate = r;
    } else {
      return why = "unknown field '" + key + "'", false;
    }
    return true;
  };
  for (char c : u.request) {
    if (c == '{') ++depth;
    if (c == '}') --depth;
    if (c == ',' && depth == 0) {
      if (!take()) return std::nullopt;
    } else {
      part += c;
    }
  }
  if (!take()) return std::nullopt;
  if (u.text.empty() == u.file.empty())
    return why = "expected one of say={...} or file=...", std::nullopt;
  return u;
}
