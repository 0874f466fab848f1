// The exact text pLogger writes: the five-line header and one line per logged message.
// pLogger reuses this, and the tools use it whenever they write a new .alog.
#pragma once

#include <string>
#include <string_view>

struct AlogHeaderInfo {
  std::string file_path;           // as opened, e.g. "./LOG_ABE_.../LOG_ABE_....alog"
  double log_start = 0;            // MOOS time pLogger started at
  bool data_type_marking = false;  // adds "%% DATATYPE MARKING ON"
};

// Appends the header block, each line ending in '\n'.
void appendAlogHeader(std::string& out, const AlogHeaderInfo& info);

// The 59-'%' first and last header line.
std::string_view alogBannerLine();

// Appends one entry line (with '\n') for a string value.
void appendAlogEntry(std::string& out, double time, std::string_view var, std::string_view src,
                     std::string_view value);

// Appends one entry line (with '\n') for a double value, written with `precision` decimals.
void appendAlogEntry(std::string& out, double time, std::string_view var, std::string_view src,
                     double value, int precision = 5);

// Appends the time, variable and source columns of an entry line, each padded and followed
// by one blank, for writers that render the value themselves (binary payloads, the .blog).
void appendAlogEntryPrefix(std::string& out, double time, std::string_view var,
                           std::string_view src);

// A time column value: fixed point, 5 decimals ("12.34568", "-0.01230").
std::string formatAlogTime(double time);

// Appends the time column as pLogger writes it: formatAlogTime's text padded to 15.
void appendAlogTimeColumn(std::string& out, double time);
