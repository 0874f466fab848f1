// A behavior's own event flags (ZigZag's zigflag, OpRegionV24's save_flag, LegRun's
// mid_flag, ...): lists of VAR=value pairs by parameter name, posted with postFlagList().
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "VarDataPair.h"

class FlagLists {
 public:
  explicit FlagLists(const std::vector<std::string>& names);
  // Adds a flag to the list `param` names ("save_flag"; "saveflag" too). nullopt when it
  // names no list, else whether `value` is a VAR=value pair. Every post of a flag is
  // news: none is dropped as a repeat.
  std::optional<bool> add(const std::string& param, const std::string& value);
  // The list of `name`, empty if none was given.
  const std::vector<VarDataPair>& operator[](const std::string& name) const;

 private:
  std::map<std::string, std::vector<VarDataPair>> m_lists;
};
