#include "ShareRequest.h"

#include <cstdlib>
#include <map>

#include "MBUtils.h"

namespace {

// KEY=VALUE pairs, keys lower-cased; a repeated key keeps its last value.
std::map<std::string, std::string> pairs(const std::string& text) {
  std::map<std::string, std::string> out;
  for (std::string item : parseString(text, ',')) {
    if (item.empty()) continue;
    std::string key = tolower(biteString(item, '='));
    out[key] = item;
  }
  return out;
}

std::string requiredField(const std::string& key) {
  return "ProcessIOConfigurationString \"" + key + "\" is a required field";
}

bool numberField(const std::map<std::string, std::string>& kv, const std::string& key,
                 std::optional<double>& value, std::string& error) {
  auto it = kv.find(key);
  if (it == kv.end()) return true;
  if (!isNumber(it->second) || std::atof(it->second.c_str()) < 0) {
    error = "\"" + key + "\" must be a number >= 0, not \"" + it->second + "\"";
    return false;
  }
  value = std::atof(it->second.c_str());
  return true;
}

// Non-numeric frequencies mean "unlimited", as in the original.
double frequencyValue(const std::string& text) {
  if (!isNumber(text)) return 0;
  double f = std::atof(text.c_str());
  return f > 0 ? f : 0;
}

const char* const kKnownKeys[] = {"src_name", "dest_name",  "route",      "frequency",
                                  "duration", "max_shares", "white_list", "cmd"};

void warnUnknown(const std::map<std::string, std::string>& kv, ShareRequest& out) {
  for (const auto& [key, value] : kv) {
    bool known = false;
    for (const char* k : kKnownKeys) known = known || key == k;
    if (!known) out.warnings.push_back("unknown field \"" + key + "\" ignored");
  }
}

ShareRequest failed(std::string error) {
  ShareRequest r;
  r.error = std::move(error);
  return r;
}

}  // namespace

bool ShareRequestParser::routes(const std::string& list, std::vector<ShareRoute>& out,
                                std::string& error) const {
  for (const std::string& item : parseString(list, '&')) {
    if (item.empty()) continue;
    RouteParse p = parseRoute(item, multicast_, resolve_);
    if (!p.route) {
      error = p.error;
      return false;
    }
    out.push_back(*p.route);
  }
  if (out.empty()) error = requiredField("route");
  return !out.empty();
}

ShareRequest ShareRequestParser::output(const std::string& line) const {
  const std::string text = removeWhite(line);
  if (strContains(text, "route") || strContains(text, "Route")) return longOutput(text);
  return shortOutput(text);
}

ShareRequest ShareRequestParser::longOutput(const std::string& text) const {
  const auto kv = pairs(text);
  auto src = kv.find("src_name");
  if (src == kv.end() || src->second.empty()) return failed(requiredField("src_name"));
  auto route = kv.find("route");
  if (route == kv.end() || route->second.empty()) return failed(requiredField("route"));
  ShareSpec base;
  base.src_name = src->second;
  if (auto dest = kv.find("dest_name"); dest != kv.end()) base.dest_name = dest->second;
  if (auto f = kv.find("frequency"); f != kv.end()) base.frequency = frequencyValue(f->second);
  std::string error;
  std::optional<double> max_shares;
  if (!numberField(kv, "duration", base.duration, error) ||
      !numberField(kv, "max_shares", max_shares, error))
    return failed(error);
  if (max_shares) base.max_shares = static_cast<unsigned long>(*max_shares);
  std::vector<ShareRoute> found;
  if (!routes(route->second, found, error)) return failed(error);
  ShareRequest out;
  warnUnknown(kv, out);
  for (const ShareRoute& r : found) {
    ShareSpec spec = base;
    spec.route = r;
    out.outputs.push_back(spec);
  }
  return out;
}

ShareRequest ShareRequestParser::shortOutput(const std::string& text) const {
  const size_t arrow = text.find("->");
  if (arrow == std::string::npos || arrow == 0)
    return failed("error: short hand failed to parse " + text + " no SRC->ROUTE mapping");
  const std::string src = text.substr(0, arrow);
  ShareRequest out;
  for (std::string item : parseString(text.substr(arrow + 2), '&')) {
    if (item.empty()) continue;
    ShareSpec spec;
    spec.src_name = src;
    if (item.find('@') != std::string::npos) {
      std::string freq = item.substr(item.find('@') + 1);
      item = item.substr(0, item.find('@'));
      spec.frequency = frequencyValue(freq);
    }
    const std::vector<std::string> parts = parseString(item, ':');
    const bool multicast = strContains(item, "multicast_");
    const std::string fail = "error: short hand failed to parse " + item;
    if (!multicast && parts.size() < 2) return failed(fail + " not enough parts in route");
    if ((multicast && parts.size() > 2) || (!multicast && parts.size() > 3))
      return failed(fail + " too many parts to the route");
    std::string route_text = item;
    if ((multicast && parts.size() == 2) || parts.size() == 3) {
      spec.dest_name = parts[0];
      route_text = item.substr(parts[0].size() + 1);
    }
    RouteParse p = parseRoute(route_text, multicast_, resolve_);
    if (!p.route) return failed(p.error);
    spec.route = *p.route;
    out.outputs.push_back(spec);
  }
  if (out.outputs.empty())
    return failed("error: short hand failed to parse " + text + " not enough parts in route");
  return out;
}

ShareRequest ShareRequestParser::input(const std::string& line) const {
  const auto kv = pairs(removeWhite(line));
  auto route = kv.find("route");
  if (route == kv.end() || route->second.empty()) return failed(requiredField("route"));
  std::vector<ShareRoute> found;
  std::string error;
  if (!routes(route->second, found, error)) return failed(error);
  std::vector<std::string> white_list;
  if (auto w = kv.find("white_list"); w != kv.end())
    for (const std::string& pattern : parseString(w->second, '&'))
      if (!pattern.empty()) white_list.push_back(pattern);
  ShareRequest out;
  warnUnknown(kv, out);
  for (const ShareRoute& r : found) out.inputs.push_back({r, white_list});
  return out;
}

ShareRequest ShareRequestParser::shortOutputs(const std::string& list) const {
  ShareRequest all;
  for (const std::string& mapping : parseString(removeWhite(list), ',')) {
    if (mapping.empty()) continue;
    ShareRequest one = shortOutput(mapping);
    if (!one.ok()) return one;
    all.outputs.insert(all.outputs.end(), one.outputs.begin(), one.outputs.end());
  }
  return all;
}

ShareRequest ShareRequestParser::shortInputs(const std::string& list) const {
  ShareRequest all;
  for (const std::string& item : parseString(removeWhite(list), ',')) {
    if (item.empty()) continue;
    std::vector<ShareRoute> found;
    std::string error;
    if (!routes(item, found, error)) return failed(error);
    for (const ShareRoute& r : found) all.inputs.push_back({r, {}});
  }
  return all;
}

ShareRequest ShareRequestParser::command(const std::string& text) const {
  const std::string clean = removeWhite(text);
  const auto kv = pairs(clean);
  std::string cmd;
  if (auto it = kv.find("cmd"); it != kv.end()) cmd = it->second;
  ShareRequest out;
  if (cmd == "output")
    out = longOutput(clean);
  else if (cmd == "input")
    out = input(clean);
  else
    out = failed("cmd=" + cmd + " - " + cmd + " was neither \"output\" or \"input\"");
  if (!out.ok()) out.error = "oops failed to parse dynamic request: \"" + out.error + "\"";
  return out;
}
