#include "ModeMatch.h"

#include <vector>

#include "MBUtils.h"

namespace {

std::vector<std::string> components(const std::string& mode) {
  std::vector<std::string> parts;
  for (const auto& part : parseString(mode, ':')) parts.push_back(tolower(stripBlankEnds(part)));
  return parts;
}

// Whether `inner` occurs as a contiguous run inside `outer`.
bool containsRun(const std::vector<std::string>& outer, const std::vector<std::string>& inner) {
  if (inner.empty() || inner.size() > outer.size()) return false;
  for (size_t start = 0; start + inner.size() <= outer.size(); ++start) {
    bool all = true;
    for (size_t i = 0; i < inner.size() && all; ++i) all = outer[start + i] == inner[i];
    if (all) return true;
  }
  return false;
}

}  // namespace

bool modeMatch(const std::string& a, const std::string& b) {
  const auto pa = components(a);
  const auto pb = components(b);
  return pa.size() >= pb.size() ? containsRun(pa, pb) : containsRun(pb, pa);
}
