#include "MissionHashReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "AlogEntry.h"
#include "MBUtils.h"
#include "NodeName.h"
#include "NumberFormat.h"

void MissionHashReport::add(const AlogEntry& entry) {
  const std::string_view var = entry.var;
  if (var == "MISSION_HASH") {
    const std::string value(trimmedValue(entry));
    std::string mhash, utc;
    tokParse(value, "mhash", ',', '=', mhash);
    tokParse(value, "utc", ',', '=', utc);
    if (mhash.empty()) mhash = value;
    auto it = std::find_if(hashes_.begin(), hashes_.end(),
                           [&](const Hash& h) { return h.mhash == mhash; });
    if (it == hashes_.end()) it = hashes_.insert(hashes_.end(), Hash{mhash, utc, 0});
    current_ = static_cast<size_t>(it - hashes_.begin());
  } else if (var == "DB_UPTIME" && name_.empty()) {
    name_ = nodeNameOfSource(entry.src).value_or("");
    if (name_ == "shoreside") name_ = "shore";
  } else if (var == "NAV_SPEED") {
    setDoubleOnString(speed_, std::string(trimmedValue(entry)));
  } else if (var == "NAV_X" || var == "NAV_Y") {
    double v = 0;
    if (!setDoubleOnString(v, std::string(trimmedValue(entry)))) return;
    if (var == "NAV_X") {
      x_ = v;
      have_x_ = true;
      return;
    }
    if (!have_x_) return;
    // The log's duration is the time of its last position, as the original reports it.
    nav_duration_ = entry.timestamp;
    // A leg counts while the vehicle reports speed: a vehicle drifting at rest adds nothing.
    // This reproduces the original's odometry (docs/alog-tools.md).
    if (have_point_ && speed_ > 0) {
      const double leg = std::hypot(x_ - last_x_, v - last_y_);
      odometry_ += leg;
      if (!hashes_.empty()) hashes_[current_].odometry += leg;
    }
    last_x_ = x_;
    last_y_ = v;
    have_point_ = true;
  }
}

MissionHashSummary MissionHashReport::summary() const {
  MissionHashSummary s;
  s.odometry = odometry_;
  s.duration = nav_duration_;
  s.name = name_;
  // The first of equally long hashes wins, so a log without motion reports its first.
  const Hash* best = nullptr;
  for (const auto& h : hashes_) {
    if (!best || h.odometry > best->odometry) best = &h;
  }
  if (best) {
    s.mhash = best->mhash;
    s.utc = best->utc;
  }
  return s;
}

std::string MissionHashReport::xhash(const MissionHashSummary& s) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "-%03ldS-%03ldM", std::lround(s.duration),
                std::lround(s.odometry));
  return toupper(s.name) + buf;
}

void MissionHashReport::print(std::ostream& os, const std::string& file, uint64_t lines) const {
  const MissionHashSummary s = summary();
  os << "Analyzing odometry in file : " << file << "\n";
  os << withCommas(lines) << " total alog file lines.\n";
  os << std::string(50, '-') << "\n";
  os << "MHash:      " << s.mhash << "\n";
  os << "Odometry:   " << doubleToStringX(s.odometry, 1) << "\n";
  os << "Duration:   " << doubleToStringX(s.duration, 1) << "\n";
  os << "Node Name:  " << s.name << "\n";
  os << "UTC:        " << s.utc << "\n";
  os << "Full List of MHashes noted:\n";
  // The original labels each hash's odometry "secs"; kept for scripts that parse it.
  for (const auto& h : hashes_)
    os << "[" << h.mhash << "]: " << doubleToString(h.odometry, 2) << " secs\n";
}
