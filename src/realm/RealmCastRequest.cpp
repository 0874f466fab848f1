#include "RealmCastRequest.h"

#include "MBUtils.h"

std::string RealmCastRequest::content() const {
  if (!isWatch()) return proc;
  std::string out = "vars=";
  for (size_t i = 0; i < vars.size(); ++i) out += (i ? "," : "") + vars[i];
  return out;
}

std::optional<RealmCastRequest> RealmCastRequest::parse(const std::string& text) {
  RealmCastRequest r;
  for (const std::string& raw : parseString(text, ',')) {
    std::string value = stripBlankEnds(raw);
    const std::string key = tolower(biteStringX(value, '='));
    if (key == "client") {
      r.client = value;
    } else if (key == "duration") {
      if (!setDoubleOnString(r.duration, value)) return std::nullopt;
    } else if (key == "proc") {
      r.proc = value;
    } else if (key == "vars") {
      for (const std::string& v : parseString(value, ':'))
        if (!stripBlankEnds(v).empty()) r.vars.push_back(stripBlankEnds(v));
    } else if (key == "nosrc") {
      r.format.show_source = false;
    } else if (key == "nocom" || key == "nocomm") {
      r.format.show_community = false;
    } else if (key == "nosub" || key == "nosubs") {
      r.format.show_subscriptions = false;
    } else if (key == "mask") {
      r.format.mask = true;
    } else if (key == "wrap") {
      r.format.wrap = true;
    } else if (key == "trunc") {
      r.format.trunc = true;
    } else if (key == "utc") {
      r.format.utc = true;
    }
  }
  if (r.client.empty() || r.duration <= 0 || (r.proc.empty() && r.vars.empty()))
    return std::nullopt;
  return r;
}
