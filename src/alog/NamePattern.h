// A variable or source name given on an alog tool's command line. As documented, the only
// wildcard is a trailing '*' (prefix match): "NAV_*" matches NAV_X, "*_SPEED" matches
// nothing but the literal text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

class NamePattern {
 public:
  explicit NamePattern(std::string text);
  bool matches(std::string_view name) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string stem_;  // text_ without the trailing '*'
  bool prefix_ = false;
};

// A list of patterns matched against an entry's variable or source.
class NamePatternList {
 public:
  void add(std::string text) { patterns_.emplace_back(std::move(text)); }
  bool empty() const { return patterns_.empty(); }
  bool matchesName(std::string_view name) const;
  // An entry matches if its variable, its whole source or its source's app name does.
  bool matchesEntry(std::string_view var, std::string_view src) const;

 private:
  std::vector<NamePattern> patterns_;
};
