#include "ValueLayout.h"

std::string truncateValue(const std::string& text, size_t max_len) {
  if (text.size() <= max_len) return text;
  return text.substr(0, max_len) + "...";
}

std::vector<std::string> wrapValue(const std::string& text, size_t line_len) {
  if (line_len == 0 || text.size() <= line_len) return {text};
  std::vector<std::string> lines;
  for (size_t i = 0; i < text.size(); i += line_len) lines.push_back(text.substr(i, line_len));
  return lines;
}
