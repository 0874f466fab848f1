#include "NodeRecord.h"

#include "MBUtils.h"

namespace {
struct Field {
  std::string key;
  std::string value;
  bool numeric;
};

// The fields of a record in the report's order (that of the guide's JSON example, with the
// local position after the name).
std::vector<Field> fields(const NodeRecord& r) {
  std::vector<Field> f;
  auto num = [&f](const char* k, const std::optional<double>& v, int prec) {
    if (v) f.push_back({k, doubleToStringX(*v, prec), true});
  };
  auto str = [&f](const char* k, const std::string& v) {
    if (!v.empty()) f.push_back({k, v, false});
  };
  str("NAME", r.name);
  num("X", r.x, 2);
  num("Y", r.y, 2);
  num("SPD", r.speed, 2);
  num("HDG", r.heading, 2);
  num("DEP", r.depth, 2);
  num("LAT", r.lat, 8);
  num("LON", r.lon, 8);
  str("TYPE", r.type);
  str("COLOR", r.color);
  str("GROUP", r.group);
  str("MODE", r.mode);
  str("ALLSTOP", r.allstop);
  if (r.index) f.push_back({"INDEX", uintToString(*r.index), true});
  num("YAW", r.yaw, 6);
  num("TIME", r.time, 2);
  num("LENGTH", r.length, 2);
  num("BEAM", r.beam, 2);
  str("LOAD_WARNING", r.load_warning);
  for (const auto& [k, v] : r.extras) f.push_back({k, v, isNumber(v, false)});
  return f;
}

std::string jsonQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool applyField(NodeRecord& r, const std::string& key_in, const std::string& value) {
  const std::string key = toupper(key_in);
  double d = 0;
  auto number = [&](std::optional<double>& target) {
    if (!setDoubleOnString(d, value)) return false;
    target = d;
    return true;
  };
  if (key == "NAME")
    r.name = value;
  else if (key == "X")
    return number(r.x);
  else if (key == "Y")
    return number(r.y);
  else if (key == "LAT")
    return number(r.lat);
  else if (key == "LON" || key == "LONG")
    return number(r.lon);
  else if (key == "SPD")
    return number(r.speed);
  else if (key == "HDG")
    return number(r.heading);
  else if (key == "DEP")
    return number(r.depth);
  else if (key == "YAW")
    return number(r.yaw);
  else if (key == "TIME" || key == "UTC_TIME")
    return number(r.time);
  else if (key == "LENGTH")
    return number(r.length);
  else if (key == "BEAM")
    return number(r.beam);
  else if (key == "TYPE")
    r.type = value;
  else if (key == "COLOR")
    r.color = value;
  else if (key == "GROUP")
    r.group = value;
  else if (key == "MODE")
    r.mode = value;
  else if (key == "ALLSTOP")
    r.allstop = value;
  else if (key == "LOAD_WARNING")
    r.load_warning = value;
  else if (key == "INDEX") {
    if (!setDoubleOnString(d, value) || d < 0) return false;
    r.index = static_cast<unsigned long>(d);
  } else
    r.extras.emplace_back(key_in, value);
  return true;
}
}  // namespace

std::string NodeRecord::getSpec() const {
  std::string s;
  for (const Field& f : fields(*this)) s += (s.empty() ? "" : ",") + f.key + "=" + f.value;
  return s;
}

std::string NodeRecord::getJSON() const {
  std::string s = "{";
  bool first = true;
  for (const Field& f : fields(*this)) {
    if (!first) s += ", ";
    first = false;
    s += jsonQuote(f.key) + ": " + (f.numeric ? f.value : jsonQuote(f.value));
  }
  return s + "}";
}

std::optional<NodeRecord> stringToNodeRecord(const std::string& report) {
  NodeRecord r;
  const std::string s = stripBlankEnds(report);
  if (s.size() >= 2 && s.front() == '{' && s.back() == '}') {
    for (const std::string& raw : parseStringQ(s.substr(1, s.size() - 2), ',')) {
      std::string rest = stripBlankEnds(raw);
      if (rest.empty()) continue;
      // The key is quoted; the value is a quoted string or a bare number.
      if (rest.front() != '"') return std::nullopt;
      const size_t close = rest.find('"', 1);
      if (close == std::string::npos) return std::nullopt;
      const std::string key = rest.substr(1, close - 1);
      std::string after = stripBlankEnds(rest.substr(close + 1));
      if (after.empty() || after.front() != ':') return std::nullopt;
      std::string value = stripBlankEnds(after.substr(1));
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
        value = findReplace(value.substr(1, value.size() - 2), "\\\"", "\"");
      if (!applyField(r, key, value)) return std::nullopt;
    }
  } else {
    for (const std::string& raw : parseString(s, ',')) {
      std::string rest = stripBlankEnds(raw);
      if (rest.empty()) continue;
      if (rest.find('=') == std::string::npos) return std::nullopt;
      const std::string key = biteStringX(rest, '=');
      if (!applyField(r, key, rest)) return std::nullopt;
    }
  }
  if (r.name.empty()) return std::nullopt;
  return r;
}
