// The helm's duplication filter (guide §5.8): drops behavior posts that repeat the value
// last posted under the same key, which shrinks logs by well over half.
#pragma once

#include <map>
#include <string>

#include "VarDataPair.h"

class DuplicationFilter {
 public:
  // True when the post should go out. The key is the behavior name + variable + the
  // poster's key; the poster's key "repeatable" always passes.
  bool pass(const std::string& behavior, const VarDataPair& post);
  // HELM_MAP_CLEAR: forget everything, so the next post of every key goes out.
  void clear() { m_last.clear(); }

 private:
  std::map<std::string, std::string> m_last;  // key -> typed value text
};
