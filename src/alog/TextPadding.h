// Blank padding of text to a column width, for the tools' reports and the .alog columns.
// Text as wide as the column or wider is left whole.
#pragma once

#include <string>
#include <string_view>

// Appends `text`, then blanks up to `width` (text on the left of its column).
inline void appendPadRight(std::string& out, std::string_view text, size_t width) {
  out.append(text);
  if (text.size() < width) out.append(width - text.size(), ' ');
}

// Appends blanks up to `width`, then `text` (text on the right of its column).
inline void appendPadLeft(std::string& out, std::string_view text, size_t width) {
  if (text.size() < width) out.append(width - text.size(), ' ');
  out.append(text);
}

// "ab", 4 -> "ab  ".
inline std::string padRight(std::string_view text, size_t width) {
  std::string out;
  appendPadRight(out, text, width);
  return out;
}

// "ab", 4 -> "  ab".
inline std::string padLeft(std::string_view text, size_t width) {
  std::string out;
  appendPadLeft(out, text, width);
  return out;
}
