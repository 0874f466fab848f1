#include "NodeComms.h"

#include <cmath>

#include "MBUtils.h"
#include "NodeMessage.h"
#include "XYCommsPulse.h"

namespace {
// Pulse colors for vehicles whose reports carry no COLOR, in order of discovery.
const char* const kPalette[] = {"orange", "green", "blue", "red", "yellow", "purple", "cyan"};

bool sameName(const std::string& a, const std::string& b) { return tolower(a) == tolower(b); }
}  // namespace

NodeComms::NodeComms(NodeCommsConfig config) : config_(std::move(config)) {}

bool NodeComms::handleReport(const std::string& spec, double now) {
  std::optional<NodeRecord> rec = stringToNodeRecord(spec);
  if (!rec || rec->name.empty()) return false;
  if (!config_.ignore_group.empty() && sameName(rec->group, config_.ignore_group)) return false;
  if ((!rec->x || !rec->y) && rec->lat && rec->lon && geodesy_) {
    double north = 0, east = 0;
    if (geodesy_->LatLong2LocalUTM(*rec->lat, *rec->lon, north, east)) {
      rec->x = east;
      rec->y = north;
    }
  }
  const std::string key = toupper(rec->name);
  auto [it, added] = vehicles_.try_emplace(key);
  Vehicle& v = it->second;
  if (added) {
    v.first_rx = now;
    v.pulse_color = kPalette[(vehicles_.size() - 1) % std::size(kPalette)];
  }
  if (!rec->color.empty()) v.pulse_color = rec->color;
  v.name = rec->name;
  v.x = rec->x;
  v.y = rec->y;
  v.report = rec->getSpec();
  v.record = std::move(*rec);
  v.last_rx = now;
  ++v.reports_rx;
  v.updated = true;
  v.unc_pending = true;
  ++reports_rx_;
  return true;
}

bool NodeComms::handleStealth(const std::string& spec) {
  auto f = parseVehicleFactor(spec, "stealth");
  if (f) config_.stealth[f->first] = f->second;
  return f.has_value();
}

bool NodeComms::handleEarange(const std::string& spec) {
  auto f = parseVehicleFactor(spec, "earange");
  if (f) config_.earange[f->first] = f->second;
  return f.has_value();
}

void NodeComms::handleFullReportRequest(const std::string& vname) {
  const std::string dest = toupper(stripBlankEnds(vname));
  auto it = vehicles_.find(dest);
  if (it == vehicles_.end()) return;
  for (const auto& [key, v] : vehicles_)
    if (key != dest) it->second.full_report_from.insert(key);
}

bool NodeComms::setSharedReports(const std::string& value) {
  auto interval = parseSharedReportsInterval(value);
  if (interval) config_.shared_reports_interval = *interval;
  return interval.has_value();
}

double NodeComms::stealthOf(const std::string& key) const {
  auto it = config_.stealth.find(key);
  return it == config_.stealth.end() ? 1 : it->second;
}

double NodeComms::earangeOf(const std::string& key) const {
  auto it = config_.earange.find(key);
  return it == config_.earange.end() ? 1 : it->second;
}

std::optional<double> NodeComms::rangeBetween(const Vehicle& a, const Vehicle& b) const {
  if (!a.x || !a.y || !b.x || !b.y) return std::nullopt;
  return std::hypot(*a.x - *b.x, *a.y - *b.y);
}

Posting NodeComms::pulse(const Vehicle& src, const Vehicle& dest, const std::string& label,
                         const std::string& color, double now) const {
  XYCommsPulse p(src.x.value_or(0), src.y.value_or(0), dest.x.value_or(0), dest.y.value_or(0));
  p.set_label(label);
  p.set_duration(config_.pulse_duration);
  p.set_beam_width(7);
  p.set_fill(0.35);
  p.set_color("edge", color);
  p.set_color("fill", color);
  p.set_edge_size(1);
  p.set_time(now);
  return Posting::text("VIEW_COMMS_PULSE", p.get_spec());
}

void NodeComms::forwardReport(const std::string& src_key, Vehicle& src, double now, Postings& out) {
  for (auto& [dest_key, dest] : vehicles_) {
    if (dest_key == src_key || stale(dest, now)) continue;
    const std::optional<double> range = rangeBetween(src, dest);
    const bool forced = dest.full_report_from.erase(src_key) > 0;
    if (!forced) {
      auto last = src.last_rpt_sent.find(dest_key);
      if (config_.min_rpt_interval > 0 && last != src.last_rpt_sent.end() &&
          now - last->second < config_.min_rpt_interval)
        continue;
      const bool group_ok = !config_.groups || sameName(src.record.group, dest.record.group);
      if (!range ||
          !reportReaches(config_.range, *range, stealthOf(src_key), earangeOf(dest_key), group_ok))
        continue;
    }
    out.push_back(Posting::text("NODE_REPORT_" + dest_key, src.report));
    src.last_rpt_sent[dest_key] = now;
    ++dest.reports_sent_to;
    ++reports_sent_;
    if (config_.view_node_rpt_pulses && range)
      out.push_back(pulse(src, dest, src_key + "2" + dest_key, src.pulse_color, now));
  }
}

void NodeComms::routeMessage(const std::string& spec, double now, Postings& out) {
  ++msg_stats_.received;
  events_.push_back("Msg rec'd: " + spec);
  const std::optional<NodeMessage> msg = parseNodeMessage(spec);
  if (!msg || !msg->valid()) {
    ++msg_stats_.invalid;
    return;
  }
  const std::string src_key = toupper(msg->getSourceNode());
  auto src_it = vehicles_.find(src_key);
  if (src_it == vehicles_.end() || !src_it->second.x) {
    ++msg_stats_.missing_info;  // no position for the sender: its range is unknown
    return;
  }
  Vehicle& src = src_it->second;
  ++src.msgs_rx;
  src.last_msg_rx = now;
  // Attempts inside the interval do not count; any attempt after it restarts it, whether it
  // then gets through or not (guide 95.4.2).
  if (src.last_msg_attempt && now - *src.last_msg_attempt < config_.min_msg_interval) {
    ++msg_stats_.too_recent;
    return;
  }
  src.last_msg_attempt = now;
  if (msg->isString() && msg->length() > config_.max_msg_length) {
    ++msg_stats_.too_long;
    return;
  }

  std::set<std::string> dests;  // a vehicle named twice or also in the group gets it once
  for (const std::string& name : msg->destNodes()) {
    if (sameName(name, "all")) {
      for (const auto& [key, v] : vehicles_) dests.insert(key);
    } else if (vehicles_.count(toupper(name))) {
      dests.insert(toupper(name));
    }
  }
  if (!msg->getDestGroup().empty())
    for (const auto& [key, v] : vehicles_)
      if (sameName(v.record.group, msg->getDestGroup())) dests.insert(key);
  dests.erase(src_key);
  if (dests.empty()) {
    ++msg_stats_.missing_info;
    return;
  }
  for (const std::string& key : dests) {
    Vehicle& dest = vehicles_[key];
    if (stale(dest, now)) {
      ++msg_stats_.stale_receiver;
      continue;
    }
    if (config_.msg_groups && !sameName(src.record.group, dest.record.group)) {
      ++msg_stats_.group_mismatch;
      continue;
    }
    const std::optional<double> range = rangeBetween(src, dest);
    if (!range) {
      ++msg_stats_.missing_info;
      continue;
    }
    if (!messageReaches(config_.range, *range, stealthOf(src_key), earangeOf(key))) {
      ++msg_stats_.range_too_far;
      continue;
    }
    out.push_back(Posting::text("NODE_MESSAGE_" + key, spec));
    ++dest.msgs_sent_to;
    ++msg_stats_.sent;
    out.push_back(pulse(src, dest, src_key + "2" + key + "_MSG", config_.msg_color, now));
  }
}

Postings NodeComms::iterate(double now, double real_now) {
  Postings out;
  for (auto it = vehicles_.begin(); it != vehicles_.end();)
    it = (now - it->second.last_rx > config_.stale_forget) ? vehicles_.erase(it) : std::next(it);

  for (auto& [key, v] : vehicles_) {
    if (!v.updated) continue;
    forwardReport(key, v, now, out);
    v.updated = false;
  }
  std::vector<std::string> msgs;
  msgs.swap(pending_msgs_);
  for (const std::string& spec : msgs) routeMessage(spec, now, out);

  if (config_.shared_reports_interval >= 0) {
    for (auto& [key, v] : vehicles_) {
      if (!v.unc_pending ||
          (v.last_unc_real >= 0 && real_now - v.last_unc_real < config_.shared_reports_interval))
        continue;
      out.push_back(Posting::text("NODE_REPORT_UNC", v.report));
      v.unc_pending = false;
      v.last_unc_real = real_now;
    }
  }
  return out;
}

std::vector<std::string> NodeComms::takeEvents() {
  std::vector<std::string> e;
  e.swap(events_);
  return e;
}

unsigned NodeComms::staleVehicles(double now) const {
  unsigned n = 0;
  for (const auto& [key, v] : vehicles_)
    if (stale(v, now)) ++n;
  return n;
}
