#include "BridgeSpec.h"

#include <algorithm>

#include "MBUtils.h"

std::optional<BridgeSpec> BridgeSpec::parse(const std::string& spec, std::string& why) {
  BridgeSpec b;
  for (const std::string& part : parseString(spec, ',')) {
    std::string value = removeWhite(part);
    if (value.empty()) continue;
    const std::string key = tolower(biteString(value, '='));
    if (key == "src")
      b.src = value;
    else if (key == "alias")
      b.alias = value;
    else
      return why = "unknown bridge field '" + key + "' (expected src, alias)", std::nullopt;
  }
  if (b.src.empty()) return why = "a bridge needs src=<variable>", std::nullopt;
  if (b.alias.empty()) b.alias = b.src;
  return b;
}

std::optional<std::vector<BridgeSpec>> qbridgeSpecs(const std::string& names, std::string& why) {
  std::vector<BridgeSpec> out;
  for (const std::string& raw : parseString(names, ',')) {
    const std::string name = stripBlankEnds(raw);
    if (name.empty()) continue;
    if (strContainsWhite(name)) return why = "bad qbridge name '" + name + "'", std::nullopt;
    out.push_back({name + "_ALL", name});
    out.push_back({name + "_$V", name});
  }
  return out;
}

std::string expandBridgeSrc(const std::string& src, const std::string& vname, unsigned index) {
  std::string s = findReplace(src, "$V", toupper(vname));
  s = findReplace(s, "$v", vname);
  return findReplace(s, "$N", uintToString(index));
}

void appendUniqueBridges(std::vector<BridgeSpec>& list, const std::vector<BridgeSpec>& add) {
  for (const BridgeSpec& b : add)
    if (std::find(list.begin(), list.end(), b) == list.end()) list.push_back(b);
}
