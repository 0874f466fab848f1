#include "SyncLogTable.h"

#include <cstdio>
#include <limits>

namespace {

constexpr size_t kCellWidth = 18;
constexpr size_t kRowsBetweenLabels = 30;

void appendCell(std::string& out, const std::string& text) {
  out.append(text);
  if (text.size() < kCellWidth) out.append(kCellWidth - text.size(), ' ');
  out.push_back(' ');
}

std::string formatG(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, value);
  return buf;
}

}  // namespace

SyncLogTable::SyncLogTable(std::vector<std::string> vars)
    : vars_(std::move(vars)), values_(vars_.size(), std::numeric_limits<double>::quiet_NaN()) {
  for (size_t i = 0; i < vars_.size(); ++i) column_of_.emplace(vars_[i], i);
}

void SyncLogTable::appendHeader(std::string& out, const std::string& banner,
                                double since_start) const {
  out.append(banner);
  out.append("%%   (1) TIME \n");
  for (size_t i = 0; i < vars_.size(); ++i)
    out.append("%%   (").append(std::to_string(i + 2)).append(") ").append(vars_[i]).append("\n");
  out.append(56, '%').push_back('\n');
  appendLabels(out, since_start);
}

void SyncLogTable::appendLabels(std::string& out, double since_start) const {
  appendCell(out, "%% TIME");
  for (const std::string& v : vars_) appendCell(out, v);
  out.push_back('\n');
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "[%7.2f]", since_start);
  appendCell(out, "%% TIME");
  for (size_t i = 0; i < vars_.size(); ++i) appendCell(out, stamp);
  out.push_back('\n');
}

void SyncLogTable::note(const CMOOSMsg& msg) {
  auto it = column_of_.find(msg.GetKey());
  if (it == column_of_.end()) return;
  values_[it->second] = msg.IsDouble() ? msg.GetDouble() : std::numeric_limits<double>::quiet_NaN();
}

void SyncLogTable::appendRow(std::string& out, double since_start) {
  appendCell(out, formatG(since_start, 7));
  for (double& v : values_) {
    appendCell(out, std::isnan(v) ? std::string("NaN") : formatG(v, 6));
    v = std::numeric_limits<double>::quiet_NaN();
  }
  out.push_back('\n');
  if (rows_++ % kRowsBetweenLabels == 0) appendLabels(out, since_start);
}
