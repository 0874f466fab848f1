#include "NamePattern.h"

#include "AlogEntry.h"

NamePattern::NamePattern(std::string text) : text_(std::move(text)) {
  stem_ = text_;
  if (!stem_.empty() && stem_.back() == '*') {
    stem_.pop_back();
    prefix_ = true;
  }
}

bool NamePattern::matches(std::string_view name) const {
  if (prefix_) return name.substr(0, stem_.size()) == std::string_view(stem_);
  return name == stem_;
}

bool NamePatternList::matchesName(std::string_view name) const {
  for (const auto& p : patterns_) {
    if (p.matches(name)) return true;
  }
  return false;
}

bool NamePatternList::matchesEntry(std::string_view var, std::string_view src) const {
  for (const auto& p : patterns_) {
    if (p.matches(var) || p.matches(src) || p.matches(sourceApp(src))) return true;
  }
  return false;
}
