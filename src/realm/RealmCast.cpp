#include "RealmCast.h"

#include "MBUtils.h"

namespace {

bool field(const std::string& part, const std::string& name, std::string& value) {
  if (!strBegins(part, name + "=")) return false;
  value = part.substr(name.size() + 1);
  return true;
}
}  // namespace

std::string RealmCast::serialize() const {
  std::string out = "node=" + node + kFieldSep + "proc=" + proc + kFieldSep +
                    "count=" + std::to_string(count) + kFieldSep;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += kLineSep;
    out += lines[i];
  }
  return out;
}

std::optional<RealmCast> RealmCast::parse(const std::string& text) {
  // The lines may hold "!Q!" themselves, so only the first three separators count.
  std::vector<std::string> parts;
  size_t from = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t at = text.find(kFieldSep, from);
    if (at == std::string::npos) return std::nullopt;
    parts.push_back(text.substr(from, at - from));
    from = at + std::string(kFieldSep).size();
  }
  RealmCast cast;
  std::string count;
  if (!field(parts[0], "node", cast.node) || !field(parts[1], "proc", cast.proc) ||
      !field(parts[2], "count", count) || !setUIntOnString(cast.count, count))
    return std::nullopt;
  const std::string body = text.substr(from);
  if (!body.empty()) cast.lines = parseString(body, kLineSep);
  return cast;
}
