// One line of an .alog file split into its columns, without copying: every field is a view
// into the line, which stays valid only as long as the reader's buffer does.
#pragma once

#include <string_view>

enum class AlogLineKind {
  Comment,    // header or comment line: starts with '%'
  Blank,      // empty or white space only
  Entry,      // time, variable, source [, value]
  Malformed,  // anything else (non-numeric time, missing columns, truncated)
};

struct AlogEntry {
  std::string_view line;   // the whole line without its '\n'
  std::string_view time;   // time column as written
  std::string_view var;    // MOOS variable name
  std::string_view src;    // source column, including any ":aux" parts
  std::string_view value;  // rest of the line after the source column's blanks; keeps the
                           // trailing blank pLogger writes
  double timestamp = 0;    // the time column as a number
};

// Splits `line` into `entry` and says what kind of line it is. Columns are separated by
// runs of blanks (space or tab); the value is everything after the source column.
AlogLineKind parseAlogLine(std::string_view line, AlogEntry& entry);

// The value with trailing blanks removed: what a tool prints or compares.
std::string_view trimmedValue(const AlogEntry& entry);

// True if the value column reads as a number, which is how pLogger logged a double (the
// line itself does not mark the type).
bool hasNumericValue(const AlogEntry& entry);

// The same test, with the number kept in `value` when there is one.
bool numericValue(const AlogEntry& entry, double& value);

// True for an entry stamped before the log's start. The original's tools take such a line
// for no entry at all: alogscan and alogsplit skip it, alogrm passes it through untouched
// (and --clean removes it).
inline bool hasNegativeTime(const AlogEntry& entry) {
  return !entry.time.empty() && entry.time[0] == '-';
}

// False for a line that ends right after its source column (no blank, no value).
bool hasValueColumn(const AlogEntry& entry);

// "app:aux" -> "app": the publishing process without auxiliary source details.
std::string_view sourceApp(std::string_view src);
