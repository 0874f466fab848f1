#include "AlogEntry.h"

#include <cstdint>
#include <cstring>

#include "AlogNumber.h"

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Columns are found eight bytes at a time: pLogger pads them with runs of blanks, and
// splitting lines is most of what every tool does.
constexpr uint64_t kOnes = 0x0101010101010101ULL;
constexpr uint64_t kHighs = 0x8080808080808080ULL;
constexpr uint64_t kSpaces = 0x2020202020202020ULL;
constexpr uint64_t kTabs = 0x0909090909090909ULL;

uint64_t load8(const char* p) {
  uint64_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

// High bit set in each byte of `v` that is zero (exact for the lowest such byte).
uint64_t zeroBytes(uint64_t v) { return (v - kOnes) & ~v & kHighs; }

// Index of the first non-blank at or after `i`.
[[gnu::always_inline]] inline size_t skipBlanks(std::string_view s, size_t i) {
  while (i + 8 <= s.size()) {
    const uint64_t other = load8(s.data() + i) ^ kSpaces;
    if (other == 0) {
      i += 8;
      continue;
    }
    i += static_cast<size_t>(__builtin_ctzll(other)) / 8;
    if (s[i] != '\t' && s[i] != '\r') return i;
    ++i;
  }
  while (i < s.size() && isBlank(s[i])) ++i;
  return i;
}

// Index of the first blank at or after `i`.
[[gnu::always_inline]] inline size_t skipToken(std::string_view s, size_t i) {
  while (i + 8 <= s.size()) {
    const uint64_t v = load8(s.data() + i);
    const uint64_t blanks = zeroBytes(v ^ kSpaces) | zeroBytes(v ^ kTabs);
    if (blanks != 0) {
      i += static_cast<size_t>(__builtin_ctzll(blanks)) / 8;
      // '\r' is rare; the byte loop below settles it.
      break;
    }
    i += 8;
  }
  while (i < s.size() && !isBlank(s[i])) ++i;
  return i;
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
  if (!parseAlogNumber(entry.time, entry.timestamp)) return AlogLineKind::Malformed;
  return AlogLineKind::Entry;
}

std::string_view trimmedValue(const AlogEntry& entry) {
  std::string_view v = entry.value;
  while (!v.empty() && isBlank(v.back())) v.remove_suffix(1);
  return v;
}

bool hasNumericValue(const AlogEntry& entry) {
  double unused = 0;
  return numericValue(entry, unused);
}

bool numericValue(const AlogEntry& entry, double& value) {
  return parseAlogNumber(trimmedValue(entry), value);
}

bool hasValueColumn(const AlogEntry& entry) {
  return entry.src.data() + entry.src.size() < entry.line.data() + entry.line.size();
}

std::string_view sourceApp(std::string_view src) { return src.substr(0, src.find(':')); }
