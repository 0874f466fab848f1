#include "AlogFormat.h"

#include <cstdio>
#include <ctime>

#include "TextPadding.h"

namespace {

void appendFixed(std::string& out, double value, int precision, size_t width) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof(buf), "%.*f", precision, value);
  appendPadRight(out, std::string_view(buf, n > 0 ? static_cast<size_t>(n) : 0), width);
}

}  // namespace

void appendAlogTimeColumn(std::string& out, double time) { appendFixed(out, time, 5, 15); }

void appendAlogEntryPrefix(std::string& out, double time, std::string_view var,
                           std::string_view src) {
  appendAlogTimeColumn(out, time);
  out.push_back(' ');
  appendPadRight(out, var, 20);
  out.push_back(' ');
  appendPadRight(out, src, 15);
  out.push_back(' ');
}

std::string_view alogBannerLine() {
  return "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%";
}

void appendAlogHeader(std::string& out, const AlogHeaderInfo& info) {
  out.append(alogBannerLine()).push_back('\n');
  out.append("%% LOG FILE:       ").append(info.file_path).push_back('\n');
  // pLogger stamps the epoch, not the opening time (a long-standing quirk that real
  // tools and scripts have come to expect).
  const std::time_t epoch = 0;
  char date[64] = {};
  std::tm local{};
  localtime_r(&epoch, &local);
  std::strftime(date, sizeof(date), "%a %b %e %H:%M:%S %Y", &local);
  out.append("%% FILE OPENED ON  ").append(date).push_back('\n');
  // 16 significant digits right-aligned in 20 columns, as C++ streams print it.
  char start[64];
  std::snprintf(start, sizeof(start), "%20.16g", info.log_start);
  out.append("%% LOGSTART        ").append(start).push_back('\n');
  if (info.data_type_marking) out.append("%% DATATYPE MARKING ON\n");
  out.append(alogBannerLine()).push_back('\n');
}

void appendAlogEntry(std::string& out, double time, std::string_view var, std::string_view src,
                     std::string_view value) {
  appendAlogEntryPrefix(out, time, var, src);
  out.append(value);
  out.append(" \n");
}

void appendAlogEntry(std::string& out, double time, std::string_view var, std::string_view src,
                     double value, int precision) {
  appendAlogEntryPrefix(out, time, var, src);
  appendFixed(out, value, precision, 12);
  out.append(" \n");
}

std::string formatAlogTime(double time) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.5f", time);
  return buf;
}
