#include "OutputTable.h"

#include <algorithm>
#include <sstream>

#include "MBUtils.h"
#include "WildcardMatch.h"

bool OutputRoute::active(double now) const {
  if (one_shot) return true;
  if (max_shares && sent >= *max_shares) return false;
  // duration=0 on a brand-new route: never active (only a restatement makes it send once).
  if (duration && now - stated_at >= *duration) return false;
  return true;
}

bool OutputRoute::dueAt(double now) const {
  if (!active(now)) return false;
  if (one_shot || frequency <= 0 || last_sent < 0) return true;
  return now - last_sent >= 1.0 / frequency;
}

namespace {

bool isWildcardSource(const std::string& src) {
  return src.find_first_of("*?:") != std::string::npos;
}

OutputRoute fromSpec(const ShareSpec& s, const std::string& dest, double now) {
  OutputRoute r;
  r.dest_name = dest;
  r.route = s.route;
  r.frequency = s.frequency;
  r.duration = s.duration;
  r.max_shares = s.max_shares;
  r.stated_at = now;
  return r;
}

}  // namespace

bool OutputTable::place(const std::string& var, const OutputRoute& r, double now,
                        bool& restated_zero) {
  restated_zero = false;
  std::list<OutputRoute>& routes = plain_[var];
  for (OutputRoute& old : routes) {
    if (old.dest_name != r.dest_name || !(old.route == r.route)) continue;
    old.frequency = r.frequency;
    old.duration = r.duration;
    old.max_shares = r.max_shares;
    old.stated_at = now;
    old.sent = 0;
    restated_zero = r.duration && *r.duration == 0;
    old.one_shot = restated_zero;
    return false;
  }
  routes.push_back(r);
  return true;
}

OutputTable::Effect OutputTable::add(const ShareSpec& spec, double now) {
  Effect e;
  if (isWildcardSource(spec.src_name)) {
    std::string text = spec.src_name;
    Wildcard w;
    w.var_pattern = biteString(text, ':');
    w.app_pattern = text.empty() ? "*" : text;
    w.spec = spec;
    for (Wildcard& old : wildcards_) {
      if (old.var_pattern == w.var_pattern && old.app_pattern == w.app_pattern &&
          old.spec.dest_name == spec.dest_name && old.spec.route == spec.route) {
        old.spec = spec;  // renewed; routes it made already stay as they are
        return e;
      }
    }
    wildcards_.push_back(w);
    e.kind = Effect::WildcardRegister;
    e.var = w.var_pattern;
    e.app_pattern = w.app_pattern;
    return e;
  }
  const std::string dest = spec.dest_name.empty() ? spec.src_name : spec.dest_name;
  bool restated_zero = false;
  place(spec.src_name, fromSpec(spec, dest, now), now, restated_zero);
  if (!exact_.count(spec.src_name)) {
    exact_[spec.src_name] = true;
    e.kind = Effect::Register;
  } else if (restated_zero) {
    e.kind = Effect::Reregister;
  }
  e.var = spec.src_name;
  return e;
}

std::string OutputTable::wildcardDest(const Wildcard& w, const std::string& var) {
  const std::string& dest = w.spec.dest_name;
  const std::string& pat = w.var_pattern;
  if (dest == "^" && std::count(pat.begin(), pat.end(), '*') == 1 &&
      pat.find('?') == std::string::npos) {
    if (pat.front() == '*') return var.substr(0, var.size() - (pat.size() - 1));
    if (pat.back() == '*') return var.substr(pat.size() - 1);
  }
  if (dest.find_first_of("*?^") != std::string::npos) return var;
  return dest + var;
}

std::vector<OutputTable::Forward> OutputTable::route(const CMOOSMsg& msg, double now,
                                                     std::vector<std::string>& notes) {
  const std::string& var = msg.GetKey();
  for (Wildcard& w : wildcards_) {
    if (std::find(w.created.begin(), w.created.end(), var) != w.created.end()) continue;
    if (!wildcardMatch(w.var_pattern, var) || !wildcardMatch(w.app_pattern, msg.GetSource()))
      continue;
    w.created.push_back(var);
    const std::string dest = wildcardDest(w, var);
    bool restated_zero = false;
    if (place(var, fromSpec(w.spec, dest, now), now, restated_zero))
      notes.push_back("dynamically creating outgoing route : " + var + "->" + dest + " on " +
                      w.spec.route.text());
  }
  std::vector<Forward> out;
  auto it = plain_.find(var);
  if (it == plain_.end()) return out;
  for (OutputRoute& r : it->second)
    if (r.dueAt(now)) out.push_back({&r, r.dest_name});
  return out;
}

void OutputTable::markSent(Forward& f, double now) {
  f.route->sent++;
  f.route->last_sent = now;
  f.route->one_shot = false;
}

size_t OutputTable::routeCount() const {
  size_t n = 0;
  for (const auto& [var, routes] : plain_) n += routes.size();
  return n;
}

std::string OutputTable::summary() const {
  std::string out;
  for (const auto& [var, routes] : plain_) {
    if (routes.empty()) continue;
    if (!out.empty()) out += ", ";
    out += var + "->";
    bool first = true;
    for (const OutputRoute& r : routes) {
      if (!first) out += " & ";
      first = false;
      out += r.dest_name + ":" + r.route.summaryText();
    }
  }
  return out;
}

std::string OutputTable::describe() const {
  std::ostringstream s;
  s << "Standard Routes:\n";
  for (const auto& [var, routes] : plain_)
    for (const OutputRoute& r : routes) {
      s << "  " << var << " -> " << r.dest_name << " on " << r.route.text();
      if (r.frequency > 0) s << " @" << doubleToStringX(r.frequency) << "Hz";
      if (r.duration) s << " for " << doubleToStringX(*r.duration) << "s";
      if (r.max_shares) s << " max " << *r.max_shares;
      s << "\n";
    }
  s << "Wildcard Routes:\n";
  for (const Wildcard& w : wildcards_)
    s << "  " << w.var_pattern << ":" << w.app_pattern << " -> "
      << (w.spec.dest_name.empty() ? std::string("(same)") : w.spec.dest_name) << " on "
      << w.spec.route.text() << "\n";
  return s.str();
}
