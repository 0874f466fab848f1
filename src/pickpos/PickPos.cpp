#include "PickPos.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "AngleUtils.h"
#include "FleetLists.h"
#include "MBUtils.h"
#include "SnapValue.h"
#include "XYFormatUtils.h"

namespace {

// Decimals a snap value calls for: 0.1 -> 1, 0.25 -> 2, 1 or 5 -> 0.
int decimalsOf(double snap) {
  int d = 0;
  for (double s = snap; d < 6 && std::fabs(s - std::round(s)) > 1e-9; s *= 10) ++d;
  return d;
}

std::string number(double value, double snap) {
  return doubleToStringX(snapValue(value, snap), decimalsOf(snap));
}

std::vector<std::string> cycled(const std::vector<std::string>& list, unsigned amt) {
  std::vector<std::string> out;
  for (unsigned i = 0; i < amt; ++i) out.push_back(list[i % list.size()]);
  return out;
}

struct Spot {
  double x, y;
};

std::optional<std::vector<Spot>> inPolygon(const PickPosOptions& o, std::mt19937& rng,
                                           std::string& error) {
  const XYPolygon poly = string_to_poly_general(o.polygon);
  if (poly.size() < 3) {
    error = "bad polygon: " + o.polygon;
    return std::nullopt;
  }
  std::uniform_real_distribution<double> dx(poly.get_min_x(), poly.get_max_x());
  std::uniform_real_distribution<double> dy(poly.get_min_y(), poly.get_max_y());
  std::vector<Spot> spots;
  for (unsigned n = 0; n < o.amt; ++n) {
    bool placed = false;
    for (unsigned t = 0; t < o.max_tries && !placed; ++t) {
      Spot s{snapValue(dx(rng), o.psnap), snapValue(dy(rng), o.psnap)};
      if (!poly.contains(s.x, s.y)) continue;
      placed = std::none_of(spots.begin(), spots.end(), [&](const Spot& p) {
        return std::hypot(p.x - s.x, p.y - s.y) < o.buffer;
      });
      if (placed) spots.push_back(s);
    }
    if (!placed) {
      error = "could not place " + std::to_string(o.amt) + " positions " +
              doubleToStringX(o.buffer, 2) + " m apart in the polygon (try a smaller --buffer)";
      return std::nullopt;
    }
  }
  return spots;
}

std::optional<std::vector<std::string>> fromFile(const PickPosOptions& o, std::mt19937& rng,
                                                 std::string& error) {
  std::ifstream in(o.posfile);
  if (!in) {
    error = "cannot read the position file " + o.posfile;
    return std::nullopt;
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    line = stripBlankEnds(line);
    if (!line.empty() && !strBegins(line, "//")) lines.push_back(line);
  }
  if (lines.size() < o.amt) {
    error = o.posfile + " has " + std::to_string(lines.size()) + " positions, " +
            std::to_string(o.amt) + " wanted";
    return std::nullopt;
  }
  std::shuffle(lines.begin(), lines.end(), rng);
  lines.resize(o.amt);
  return lines;
}

std::string headingText(const PickPosOptions& o, const Spot* at, std::mt19937& rng) {
  double h = 0;
  if (o.heading) {
    h = *o.heading;
  } else if (o.toward_x && at) {
    h = relAng(at->x, at->y, *o.toward_x, *o.toward_y);
    if (o.heading_spread > 0)
      h += std::uniform_real_distribution<double>(-o.heading_spread, o.heading_spread)(rng);
  } else {
    return "";
  }
  h = std::fmod(std::fmod(h, 360) + 360, 360);
  return ",heading=" + number(h, o.hsnap);
}

std::optional<std::vector<std::string>> positions(const PickPosOptions& o, std::mt19937& rng,
                                                  std::string& error) {
  std::vector<std::string> out;
  if (!o.posfile.empty()) {
    auto lines = fromFile(o, rng, error);
    if (!lines) return std::nullopt;
    for (std::string& line : *lines) {
      // A heading towards a point needs the line's own x and y.
      const XYPoint p = string_to_point(line);
      Spot s{p.x(), p.y()};
      out.push_back(line + headingText(o, p.valid() ? &s : nullptr, rng));
    }
    return out;
  }
  auto spots = inPolygon(o, rng, error);
  if (!spots) return std::nullopt;
  for (const Spot& s : *spots)
    out.push_back("x=" + number(s.x, o.psnap) + ",y=" + number(s.y, o.psnap) +
                  headingText(o, &s, rng));
  return out;
}

}  // namespace

std::optional<std::vector<std::string>> pickLines(const PickPosOptions& o, std::mt19937& rng,
                                                  std::string& error) {
  switch (o.kind) {
    case PickPosOptions::Kind::Positions:
      return positions(o, rng, error);
    case PickPosOptions::Kind::Names: {
      if (!o.names.empty()) return cycled(o.names, o.amt);
      std::vector<std::string> names = fleetNames();
      if (o.reverse_names) std::reverse(names.begin(), names.end());
      return cycled(names, o.amt);
    }
    case PickPosOptions::Kind::Colors:
      return cycled(o.colors.empty() ? fleetColors() : o.colors, o.amt);
    case PickPosOptions::Kind::Speeds: {
      std::uniform_real_distribution<double> spd(o.spd_min, o.spd_max);
      std::vector<std::string> out;
      for (unsigned i = 0; i < o.amt; ++i)
        out.push_back(number(o.spd_min == o.spd_max ? o.spd_min : spd(rng), o.ssnap));
      return out;
    }
    case PickPosOptions::Kind::Groups: {
      if (o.groups_alternate) return cycled(o.groups, o.amt);
      std::vector<std::string> out;
      for (unsigned i = 0; i < o.amt; ++i) out.push_back(o.groups[i * o.groups.size() / o.amt]);
      return out;
    }
    case PickPosOptions::Kind::None:
      break;
  }
  error = "nothing to pick";
  return std::nullopt;
}
