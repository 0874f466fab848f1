#include "AlogEntry.h"

#include <charconv>

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Index of the first non-blank at or after `i`.
size_t skipBlanks(std::string_view s, size_t i) {
  while (i < s.size() && isBlank(s[i])) ++i;
  return i;
}

// Index of the first blank at or after `i`.
size_t skipToken(std::string_view s, size_t i) {
  while (i < s.size() && !isBlank(s[i])) ++i;
  return i;
}

bool parseDouble(std::string_view s, double& out) {
  if (s.empty()) return false;
  const char* first = s.data();
  // from_chars rejects a leading '+', which strtod-based readers accept.
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

AlogLineKind parseAlogLine(std::string_view line, AlogEntry& entry) {
  entry.line = line;
  const size_t t0 = skipBlanks(line, 0);
  if (t0 == line.size()) return AlogLineKind::Blank;
  if (line[t0] == '%') return AlogLineKind::Comment;

  const size_t t1 = skipToken(line, t0);
  const size_t v0 = skipBlanks(line, t1);
  const size_t v1 = skipToken(line, v0);
  const size_t s0 = skipBlanks(line, v1);
  const size_t s1 = skipToken(line, s0);
  if (s0 == s1) return AlogLineKind::Malformed;
  const size_t d0 = skipBlanks(line, s1);

  entry.time = line.substr(t0, t1 - t0);
  entry.var = line.substr(v0, v1 - v0);
  entry.src = line.substr(s0, s1 - s0);
  entry.value = line.substr(d0);
  if (!parseDouble(entry.time, entry.timestamp)) return AlogLineKind::Malformed;
  return AlogLineKind::Entry;
}

std::string_view trimmedValue(const AlogEntry& entry) {
  std::string_view v = entry.value;
  while (!v.empty() && isBlank(v.back())) v.remove_suffix(1);
  return v;
}

bool hasNumericValue(const AlogEntry& entry) {
  double unused = 0;
  return parseDouble(trimmedValue(entry), unused);
}

std::string_view sourceApp(std::string_view src) { return src.substr(0, src.find(':')); }
