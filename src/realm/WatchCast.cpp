#include "WatchCast.h"

#include "MBUtils.h"
#include "RealmCast.h"

std::string WatchCast::serialize() const {
  const std::string sep = RealmCast::kFieldSep;
  return "node=" + node + sep + "var=" + var + sep + "src=" + source + sep + "comm=" + community +
         sep + "time=" + doubleToString(time, 2) + sep + "val=" + value;
}

std::optional<WatchCast> WatchCast::parse(const std::string& text) {
  // The value comes last and may hold the separator itself.
  std::vector<std::string> parts = parseString(text, RealmCast::kFieldSep);
  if (parts.size() < 6) return std::nullopt;
  for (size_t i = 6; i < parts.size(); ++i) parts[5] += RealmCast::kFieldSep + parts[i];
  const char* names[] = {"node=", "var=", "src=", "comm=", "time=", "val="};
  for (int i = 0; i < 6; ++i)
    if (!strBegins(parts[i], names[i])) return std::nullopt;
  WatchCast w;
  auto rest = [&](int i) { return parts[i].substr(std::string(names[i]).size()); };
  w.node = rest(0);
  w.var = rest(1);
  w.source = rest(2);
  w.community = rest(3);
  if (!setDoubleOnString(w.time, rest(4))) return std::nullopt;
  w.value = rest(5);
  return w;
}
