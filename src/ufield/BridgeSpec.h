// A bridge: a local variable to be shared with another community under an alias (users guide
// 93.2.1, 94.2.3-94.2.5). Configured as `bridge = src=VAR[, alias=ALIAS]`; `qbridge = FOO, BAR`
// is short for the FOO_ALL -> FOO and FOO_$V -> FOO pair of each name.
#pragma once

#include <optional>
#include <string>
#include <vector>

struct BridgeSpec {
  std::string src;
  std::string alias;  // the name in the other community (the src when not given)

  bool operator==(const BridgeSpec& o) const { return src == o.src && alias == o.alias; }

  // "src=VAR, alias=ALIAS"; nothing without a src (or with an unknown field), with `why` set.
  static std::optional<BridgeSpec> parse(const std::string& spec, std::string& why);
};

// `qbridge = DEPLOY, RETURN`: for each name, {NAME_ALL -> NAME} then {NAME_$V -> NAME}.
// Empty names are skipped; `why` is set (and nothing returned) for a name holding white space.
std::optional<std::vector<BridgeSpec>> qbridgeSpecs(const std::string& names, std::string& why);

// The src of a bridge for one node: $V is the node name in upper case, $v as given, $N the
// node's index (1 for the first node accepted). Only the src is expanded (guide 94.2.4).
std::string expandBridgeSrc(const std::string& src, const std::string& vname, unsigned index);

// Appends `add` to `list`, skipping bridges already in it.
void appendUniqueBridges(std::vector<BridgeSpec>& list, const std::vector<BridgeSpec>& add);
