// pMissionEval's results file (guide ch. 67.3.2, 67.3.4): one line per evaluated mission,
// appended, so many runs accumulate in one file for later processing.
#pragma once

#include <string>
#include <vector>

// "white" (default) separates columns by a space, "csp" (comma-separated pairs) by ", ".
enum class ReportLineFormat { White, Csp };
bool parseReportLineFormat(const std::string& text, ReportLineFormat& format);

// Columns as already expanded, joined in the given format.
std::string makeReportLine(const std::vector<std::string>& columns, ReportLineFormat format);

// Appends `line` and a newline to the file; false with `why` when it cannot be written.
bool appendReportLine(const std::string& path, const std::string& line, std::string& why);
