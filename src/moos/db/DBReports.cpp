// The text formats of the DB's self-reports (spec §7.6-§7.7): DB_CLIENTS, DB_VARSUMMARY,
// DB_QOS, DB_RWSUMMARY and the PROC_SUMMARY answer. Each is O(variables x subscribers) and
// runs at most every 2 s of MOOS time or on request.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "DBCore.h"

namespace moos::db {
namespace {

// Local wall-clock "HH:MM:SS.mmm" of a DB time stamp; -1 ("never") renders as the second
// before the epoch, as in the original.
std::string clockText(double t) {
  const double whole = std::floor(t);
  const time_t secs = static_cast<time_t>(whole);
  const int ms = static_cast<int>((t - whole) * 1000.0);
  std::tm tm{};
  localtime_r(&secs, &tm);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%02d:%02d:%02d.%03d", tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

std::string valueText(const DBVariable& v) {
  char buf[64];
  switch (v.type) {
    case MOOS_DOUBLE:
      std::snprintf(buf, sizeof(buf), "%.1f", v.last.m_dfVal);
      return buf;
    case MOOS_STRING:
      return v.value().size() > 25 ? v.value().substr(0, 22) + "..." : v.value();
    case MOOS_BINARY_STRING: {
      const double n = static_cast<double>(v.value().size());
      if (n < 1024)
        std::snprintf(buf, sizeof(buf), "*binary* %zu    B", v.value().size());
      else if (n < 1024 * 1024)
        std::snprintf(buf, sizeof(buf), "*binary* %.3f KB", n / 1024);
      else
        std::snprintf(buf, sizeof(buf), "*binary* %.3f MB", n / (1024 * 1024));
      return buf;
    }
    default:
      return "";
  }
}

std::string joined(const std::vector<std::string>& names, char sep) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

}  // namespace

std::vector<std::string> DBCore::subscribedNames(const DBClient& c) {
  std::vector<std::string> out;
  for (DBVariable* v : sortedVariables()) {
    const Subscription* s = v->find(&c);
    if (s && s->active()) out.push_back(v->name);
  }
  return out;
}

std::string DBCore::clientsReport() const {
  std::string out;
  for (const DBClient* c : clientsNewestFirst()) out += c->name + ",";
  return out;
}

std::string DBCore::varSummaryReport() {
  std::string out;
  char line[160];
  for (const DBVariable* v : sortedVariables()) {
    const std::string writer = v->written() ? v->last.m_sSrc : "(write pending)";
    std::snprintf(line, sizeof(line), "%-20s %-20s %-20s %-4.1fHz %-2c ", v->name.c_str(),
                  clockText(v->written_at).c_str(), writer.c_str(), v->freq, v->type);
    out += line;
    out += valueText(*v);
    out += '\n';
  }
  return out;
}

std::string DBCore::qosReport() const {
  std::vector<const DBClient*> byName;
  for (const auto& [id, c] : clients_)
    if (!lockstep_ || lockstep_->isScheduled(id)) byName.push_back(c.get());
  std::sort(byName.begin(), byName.end(),
            [](const DBClient* a, const DBClient* b) { return a->name < b->name; });
  std::string out;
  for (const DBClient* c : byName) out += c->name + "=" + c->timing.format() + ",";
  return out;
}

std::string DBCore::rwSummaryReport() {
  std::vector<std::string> entries;
  for (DBClient* c : clientsNewestFirst()) {
    std::vector<std::string> pubs(c->published.begin(), c->published.end());
    entries.push_back(c->name + "=" + joined(subscribedNames(*c), ':') + "&" + joined(pubs, ':'));
  }
  return joined(entries, ',');
}

std::string DBCore::procSummary(DBClient& c) {
  std::string out = c.name + ":SUBSCRIBED=";
  for (const std::string& n : subscribedNames(c)) out += "," + n;
  out += ",PUBLISHED=";
  for (const std::string& n : c.published) out += "," + n;
  return out;
}

}  // namespace moos::db
