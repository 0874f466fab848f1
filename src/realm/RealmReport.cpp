#include "RealmReport.h"

#include <set>

#include "AppCast.h"
#include "MBUtils.h"
#include "TextTable.h"
#include "ValueLayout.h"
#include "ValueText.h"

namespace {

std::string shownValue(const CMOOSMsg& msg) {
  if (msg.GetKey() == "APPCAST" || msg.GetKey() == "REALMCAST") return "formatted report";
  return msg.IsString() ? printableText(msg.GetString()) : valueText(msg);
}

// One block: its title, a bar under it, and the table. A wrapped value continues on
// rows of its own with the other cells blank.
std::vector<std::string> block(const std::string& title, const std::set<std::string>& vars,
                               const CommunityShadow& shadow, const RealmReportOptions& o) {
  const RealmCastFormat& f = o.format;
  std::vector<std::string> headers = {"Variable"};
  if (f.show_source) headers.push_back("Source");
  headers.push_back("Time");
  if (f.show_community) headers.push_back("Comm");
  headers.push_back("Value");
  TextTable table(headers);
  for (const std::string& var : vars) {
    const CMOOSMsg* msg = shadow.latest(var);
    if (!msg && f.mask) continue;
    std::string value = msg ? shownValue(*msg) : "-";
    if (f.trunc) value = truncateValue(value, o.trunc_length);
    std::vector<std::string> pieces =
        f.wrap ? wrapValue(value, o.wrap_length) : std::vector<std::string>{value};
    std::vector<std::string> row = {var};
    if (f.show_source) row.push_back(msg ? msg->GetSource() : "-");
    const double t = msg ? (f.utc ? msg->GetTime() : msg->GetTime() - o.start_time) : 0;
    row.push_back(msg ? doubleToString(t, 2) : "never");
    if (f.show_community) row.push_back(msg ? msg->GetCommunity() : "-");
    row.push_back(pieces.front());
    table.addRow(row);
    for (size_t i = 1; i < pieces.size(); ++i) {
      std::vector<std::string> more(headers.size());
      more.back() = pieces[i];
      table.addRow(more);
    }
  }
  std::vector<std::string> lines = {"", title, std::string(title.size(), '=')};
  for (const std::string& line : parseString(table.render(), '\n'))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<std::string> realmReportLines(const CommunityShadow& shadow, const std::string& channel,
                                          unsigned count, const RealmReportOptions& options) {
  const std::string bar(AppCast::kBarWidth, '=');
  const std::string right = shadow.community() + " (" + std::to_string(count) + ")";
  const size_t used = channel.size() + right.size();
  const size_t gap = used < AppCast::kBarWidth ? AppCast::kBarWidth - used : 1;
  std::vector<std::string> lines = {bar, channel + std::string(gap, ' ') + right, bar};
  if (options.format.show_subscriptions)
    for (std::string& l : block("Subscriptions", shadow.subscriptions(channel), shadow, options))
      lines.push_back(std::move(l));
  for (std::string& l : block("Publications", shadow.publications(channel), shadow, options))
    lines.push_back(std::move(l));
  return lines;
}
