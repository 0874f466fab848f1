#include "PickPosOptions.h"

#include "MBUtils.h"

namespace {

bool optionValue(const std::string& arg, const std::string& name, std::string& value) {
  if (!strBegins(arg, name + "=")) return false;
  value = arg.substr(name.size() + 1);
  return true;
}

std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& p : parseString(text, ','))
    if (!stripBlankEnds(p).empty()) out.push_back(stripBlankEnds(p));
  return out;
}

bool positive(const std::string& text, double& out) {
  return setDoubleOnString(out, text) && out > 0;
}

}  // namespace

std::optional<PickPosOptions> PickPosOptions::parse(const std::vector<std::string>& args,
                                                    std::string& error) {
  PickPosOptions o;
  std::vector<Kind> kinds;
  auto bad = [&](const std::string& why) {
    error = why;
    return std::nullopt;
  };
  for (const std::string& arg : args) {
    std::string v;
    double d = 0;
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--version" || arg == "-v") {
      o.version = true;
    } else if (arg == "--verbose") {
      o.verbose = true;
    } else if (optionValue(arg, "--amt", v)) {
      if (!setUIntOnString(o.amt, v) || o.amt == 0) return bad("bad --amt (want N > 0): " + arg);
    } else if (optionValue(arg, "--poly", v) || optionValue(arg, "--polygon", v)) {
      o.polygon = v;
      kinds.push_back(Kind::Positions);
    } else if (optionValue(arg, "--posfile", v)) {
      o.posfile = v;
      kinds.push_back(Kind::Positions);
    } else if (optionValue(arg, "--buffer", v)) {
      if (!setDoubleOnString(o.buffer, v) || o.buffer < 0) return bad("bad --buffer: " + arg);
    } else if (optionValue(arg, "--maxtries", v)) {
      if (!setUIntOnString(o.max_tries, v) || o.max_tries == 0)
        return bad("bad --maxtries: " + arg);
    } else if (optionValue(arg, "--psnap", v)) {
      if (!positive(v, o.psnap)) return bad("bad --psnap: " + arg);
    } else if (optionValue(arg, "--hsnap", v)) {
      if (!positive(v, o.hsnap)) return bad("bad --hsnap: " + arg);
    } else if (optionValue(arg, "--ssnap", v)) {
      if (!positive(v, o.ssnap)) return bad("bad --ssnap: " + arg);
    } else if (optionValue(arg, "--hdg", v)) {
      std::vector<std::string> parts = parseString(v, ',');
      double x = 0, y = 0;
      if (parts.size() == 1 && setDoubleOnString(d, parts[0])) {
        o.heading = d;
      } else if (parts.size() == 3 && setDoubleOnString(x, parts[0]) &&
                 setDoubleOnString(y, parts[1]) && setDoubleOnString(o.heading_spread, parts[2])) {
        o.toward_x = x;
        o.toward_y = y;
      } else {
        return bad("bad --hdg (want H, or X,Y,D): " + arg);
      }
    } else if (arg == "--vnames") {
      kinds.push_back(Kind::Names);
    } else if (optionValue(arg, "--vnames", v)) {
      o.names = commaList(v);
      kinds.push_back(Kind::Names);
    } else if (arg == "--reverse_names" || arg == "-r") {
      o.reverse_names = true;
    } else if (arg == "--colors") {
      kinds.push_back(Kind::Colors);
    } else if (optionValue(arg, "--colors", v)) {
      o.colors = commaList(v);
      kinds.push_back(Kind::Colors);
    } else if (optionValue(arg, "--spd", v)) {
      std::string hi = v;
      const std::string lo = biteStringX(hi, ':');
      if (!setDoubleOnString(o.spd_min, lo) || (!hi.empty() && !setDoubleOnString(o.spd_max, hi)))
        return bad("bad --spd (want min:max): " + arg);
      if (hi.empty()) o.spd_max = o.spd_min;
      if (o.spd_min < 0 || o.spd_max < o.spd_min)
        return bad("bad --spd (want 0 <= min <= max): " + arg);
      kinds.push_back(Kind::Speeds);
    } else if (optionValue(arg, "--grps", v)) {
      o.groups_alternate = strEnds(v, ":alt");
      if (o.groups_alternate) v.resize(v.size() - 4);
      o.groups = commaList(v);
      if (o.groups.empty()) return bad("bad --grps (want a,b[:alt]): " + arg);
      kinds.push_back(Kind::Groups);
    } else if (optionValue(arg, "--seed", v)) {
      unsigned s = 0;
      if (!setUIntOnString(s, v)) return bad("bad --seed: " + arg);
      o.seed = s;
    } else {
      return bad("unknown option " + arg + " (see --help)");
    }
  }
  if (o.help || o.version) return o;
  if (kinds.empty())
    return bad(
        "nothing to pick: give --poly, --posfile, --vnames, --colors, "
        "--spd or --grps");
  for (Kind k : kinds)
    if (k != kinds.front()) return bad("pick one kind of thing at a time");
  o.kind = kinds.front();
  if (!o.polygon.empty() && !o.posfile.empty()) return bad("give --poly or --posfile, not both");
  return o;
}
