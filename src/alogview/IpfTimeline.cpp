#include "IpfTimeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "IvPFunction.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"

namespace {

// How many BHV_IPF lines back from the time a search for one iteration's packets may go.
constexpr size_t kMaxLinesBack = 400;

// "waypt_survey^12" -> ("waypt_survey", 12).
bool splitId(const std::string& id, std::string& behavior, long& iter) {
  const size_t caret = id.rfind('^');
  if (caret == std::string::npos) return false;
  behavior = id.substr(0, caret);
  char* end = nullptr;
  iter = std::strtol(id.c_str() + caret + 1, &end, 10);
  return end && *end == '\0';
}

// The id of a packet "P,<id>,<count>,<index>,<part>".
std::string packetId(const std::string& packet) {
  if (packet.size() < 3 || packet[0] != 'P' || packet[1] != ',') return "";
  const size_t comma = packet.find(',', 2);
  return comma == std::string::npos ? "" : packet.substr(2, comma - 2);
}

std::vector<double> axis(const IvPDomain& d, int i, double step, int max_points) {
  std::vector<double> xs;
  const double lo = d.getVarLow(i), hi = d.getVarHigh(i);
  const unsigned pts = d.getVarPoints(i);
  if (d.getVarName(i) == "course" && step > 0) {
    for (double c = lo; c <= hi + 1e-9; c += step) xs.push_back(c);
    return xs;
  }
  const unsigned n = std::min<unsigned>(pts, static_cast<unsigned>(std::max(2, max_points)));
  for (unsigned k = 0; k < n; ++k) xs.push_back(n == 1 ? lo : lo + (hi - lo) * k / (n - 1));
  return xs;
}

// The function's value where x_var = x and y_var = y (a variable it lacks is left out).
bool valueAt(const IvPFunction& f, const std::string& x_var, double x, const std::string& y_var,
             double y, double& out) {
  std::vector<double> point;
  for (int i = 0; i < f.getDim(); ++i) {
    const std::string v = f.getVarName(i);
    if (v == x_var)
      point.push_back(x);
    else if (v == y_var)
      point.push_back(y);
    else
      return false;
  }
  return f.evalPoint(point, out);
}

void finish(IpfSample& s) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : s.values)
    if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  s.min = std::isfinite(lo) ? lo : 0;
  s.max = std::isfinite(hi) ? hi : 0;
}

}  // namespace

IpfFrame IpfTimeline::frameAt(double t) const {
  IpfFrame frame;
  const auto& entries = log_.entries("BHV_IPF");
  size_t n = countUpTo(entries, t);
  // Walk back to the latest iteration's packets, then take every packet of that iteration.
  std::vector<std::string> packets;
  std::string storage;
  AlogEntry e;
  for (size_t back = 0; n > 0 && back < kMaxLinesBack; ++back, --n) {
    if (!log_.entryAt(entries[n - 1].off, storage, e)) continue;
    const std::string packet(trimmedValue(e));
    std::string behavior;
    long iter = 0;
    if (!splitId(packetId(packet), behavior, iter)) continue;
    if (frame.iteration < 0) frame.iteration = iter, frame.time = entries[n - 1].t;
    if (iter < frame.iteration) break;
    if (iter == frame.iteration) packets.push_back(packet);
  }
  std::reverse(packets.begin(), packets.end());
  IvPFunctionPacketJoiner joiner;
  std::map<std::string, std::unique_ptr<IvPFunction>> functions;  // by behavior
  for (const std::string& p : packets) {
    std::string id, text, error;
    if (!joiner.add(p, id, text, error)) continue;
    std::string behavior;
    long iter = 0;
    splitId(id, behavior, iter);
    IvPFunction* f = StringToIvPFunction(text, error);
    if (f) functions[behavior].reset(f);  // a repeated function replaces the first copy
  }
  for (const auto& [behavior, f] : functions) {
    const IvPDomain& d = f->getDomain();
    IpfSample s;
    s.behavior = behavior;
    s.iteration = frame.iteration;
    s.pwt = f->getPWT();
    s.pieces = f->size();
    const int xi = d.getIndex("course") >= 0 ? d.getIndex("course") : 0;
    s.x_var = d.getVarName(xi);
    if (d.size() >= 2) {
      const int yi = d.getIndex("speed") >= 0 ? d.getIndex("speed") : (xi == 0 ? 1 : 0);
      s.y_var = d.getVarName(yi);
      s.ys = axis(d, yi, 0, max_points_);
    } else {
      s.ys = {0};
    }
    s.xs = axis(d, xi, s.x_var == "course" ? course_step_ : 0, max_points_);
    for (double y : s.ys)
      for (double x : s.xs) {
        double v = 0;
        s.values.push_back(valueAt(*f, s.x_var, x, s.y_var, y, v) ? v : std::nan(""));
      }
    finish(s);
    frame.functions.push_back(std::move(s));
  }
  // The collective function: the weighted sum over course and speed.
  const IpfSample* base = nullptr;
  for (const IpfSample& s : frame.functions)
    if (s.x_var == "course" && s.y_var == "speed") base = &s;
  if (base) {
    IpfSample c = *base;
    c.behavior = "collective";
    c.pwt = 0;
    c.pieces = 0;
    std::fill(c.values.begin(), c.values.end(), 0);
    for (const auto& [behavior, f] : functions) {
      if (f->getDomain().getIndex("course") < 0 && f->getDomain().getIndex("speed") < 0) continue;
      c.pwt += f->getPWT();
      c.pieces += f->size();
      for (size_t iy = 0; iy < c.ys.size(); ++iy)
        for (size_t ix = 0; ix < c.xs.size(); ++ix) {
          double v = 0;
          if (valueAt(*f, "course", c.xs[ix], "speed", c.ys[iy], v) ||
              valueAt(*f, "course", c.xs[ix], "", 0, v) || valueAt(*f, "speed", c.ys[iy], "", 0, v))
            c.values[iy * c.xs.size() + ix] += f->getPWT() * v;
        }
    }
    finish(c);
    frame.collective = std::move(c);
  }
  return frame;
}
