#include "ResultReport.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "MBUtils.h"

bool parseReportLineFormat(const std::string& text, ReportLineFormat& format) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "white")
    format = ReportLineFormat::White;
  else if (t == "csp")
    format = ReportLineFormat::Csp;
  else
    return false;
  return true;
}

std::string makeReportLine(const std::vector<std::string>& columns, ReportLineFormat format) {
  const char* sep = format == ReportLineFormat::Csp ? ", " : " ";
  std::string line;
  for (size_t i = 0; i < columns.size(); ++i) line += (i ? sep : "") + columns[i];
  return line;
}

bool appendReportLine(const std::string& path, const std::string& line, std::string& why) {
  std::ofstream out(path, std::ios::app);
  if (out) out << line << "\n";
  out.flush();
  if (out) return true;
  why = "cannot write " + path + ": " + std::strerror(errno);
  return false;
}
