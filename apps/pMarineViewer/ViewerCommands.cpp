#include "ViewerCommands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "MBUtils.h"

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bool isQuotedValue(const std::string& v) {
  return v.size() >= 2 && v.front() == '"' && v.back() == '"';
}

}  // namespace

Poke typedPoke(const std::string& var, const std::string& raw_value) {
  Poke p;
  p.var = stripBlankEnds(var);
  const std::string v = stripBlankEnds(raw_value);
  if (isQuotedValue(v)) {
    p.value = v.substr(1, v.size() - 2);
    return p;
  }
  p.value = v;
  double d = 0;
  if (isNumber(v) && setDoubleOnString(d, v) && std::isfinite(d)) {
    p.numeric = true;
    p.number = d;
  }
  return p;
}

std::optional<Poke> parsePoke(const std::string& pair) {
  const size_t eq = pair.find('=');
  if (eq == std::string::npos) return std::nullopt;
  const std::string var = stripBlankEnds(pair.substr(0, eq));
  if (var.empty() || strContainsWhite(var)) return std::nullopt;
  return typedPoke(var, pair.substr(eq + 1));
}

std::string expandMacros(const std::string& text,
                         const std::map<std::string, std::string>& values) {
  std::string out = text;
  for (const auto& [name, value] : values)
    for (const std::string& form :
         {"$[" + name + "]", "[$" + name + "]", "$(" + name + ")", "${" + name + "}"})
      out = findReplace(out, form, value);
  return out;
}

// ---- buttons ----

std::optional<int> ViewerButtons::index(const std::string& param) {
  static const char* const words[] = {"one",     "two",       "three",    "four",     "five",
                                      "six",     "seven",     "eight",    "nine",     "ten",
                                      "eleven",  "twelve",    "thirteen", "fourteen", "fifteen",
                                      "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  const std::string p = tolower(stripBlankEnds(param));
  if (!strBegins(p, "button_")) return std::nullopt;
  const std::string rest = p.substr(7);
  for (int i = 0; i < 20; ++i)
    if (rest == words[i] || rest == std::to_string(i + 1)) return i + 1;
  return std::nullopt;
}

bool ViewerButtons::add(int index, const std::string& spec, std::string& why) {
  Button& b = buttons_[index];
  for (const std::string& raw : parseStringQ(spec, '#')) {
    const std::string part = stripBlankEnds(raw);
    if (part.empty()) continue;
    if (part.find('=') == std::string::npos) {
      b.label = part;
    } else if (parsePoke(part)) {
      b.pairs.push_back(part);
    } else {
      why = "not a VAR=value pair: " + part;
      return false;
    }
  }
  return true;
}

std::vector<Poke> ViewerButtons::press(int index, double utc) {
  std::vector<Poke> out;
  auto it = buttons_.find(index);
  if (it == buttons_.end()) return out;
  const std::map<std::string, std::string> macros = {{"BIX", std::to_string(clicks_)},
                                                     {"UTC", fixed(utc, 3)}};
  ++clicks_;
  for (const std::string& pair : it->second.pairs)
    if (auto p = parsePoke(expandMacros(pair, macros))) out.push_back(*p);
  return out;
}

// ---- actions ----

bool ViewerActions::add(const std::string& spec, bool separator_after, std::string& why) {
  std::string key;
  std::vector<Item> line;
  for (const std::string& raw : parseStringQ(spec, '#')) {
    const std::string part = stripBlankEnds(raw);
    if (part.empty()) continue;
    std::optional<Poke> p = parsePoke(part);
    if (!p) {
      why = "not a VAR=value pair: " + part;
      return false;
    }
    if (MOOSStrCmp(p->var, "menu_key"))
      key = p->value;
    else
      line.push_back({"", *p, false});
  }
  if (line.empty()) {
    why = "no VAR=value pair";
    return false;
  }
  for (Item& item : line) item.key = key;
  line.back().separator_after = separator_after;
  items_.insert(items_.end(), line.begin(), line.end());
  return true;
}

std::vector<Poke> ViewerActions::choose(size_t i) const {
  std::vector<Poke> out;
  if (i >= items_.size()) return out;
  if (items_[i].key.empty()) return {items_[i].poke};
  for (const Item& item : items_)
    if (item.key == items_[i].key) out.push_back(item.poke);
  return out;
}

// ---- mouse contexts ----

bool ClickContexts::add(Side side, const std::string& key, const std::string& spec,
                        std::string& why) {
  const std::string k = stripBlankEnds(key);
  const size_t eq = spec.find('=');
  if (eq == std::string::npos) {
    // A key with nothing to post yet; the menu still offers it.
    entries_[side].push_back({k.empty() ? stripBlankEnds(spec) : k, "", ""});
    return true;
  }
  const std::string var = stripBlankEnds(spec.substr(0, eq));
  if (var.empty() || strContainsWhite(var)) {
    why = "no variable name in: " + spec;
    return false;
  }
  entries_[side].push_back({k, var, stripBlankEnds(spec.substr(eq + 1))});
  return true;
}

std::vector<std::string> ClickContexts::keys(Side side) const {
  std::vector<std::string> out;
  for (const Entry& e : entries_[side])
    if (!e.key.empty() && std::find(out.begin(), out.end(), e.key) == out.end())
      out.push_back(e.key);
  return out;
}

std::vector<Poke> ClickContexts::click(Side side, const std::string& selected, const ClickInfo& w) {
  std::map<std::string, std::string> macros = {{"XPOS", fixed(w.x, 1)},
                                               {"YPOS", fixed(w.y, 1)},
                                               {"X", fixed(w.x, 0)},
                                               {"Y", fixed(w.y, 0)},
                                               {"IX", std::to_string(counters_[kLeft])},
                                               {"BIX", std::to_string(counters_[kRight])},
                                               {"UTC", fixed(w.utc, 3)},
                                               {"VNAME", w.active},
                                               {"VNAME_CLOSEST", w.closest},
                                               {"UP_VNAME", toupper(w.active)},
                                               {"UP_VNAME_CLOSEST", toupper(w.closest)}};
  if (w.lat) macros["LAT"] = fixed(*w.lat, 8);
  if (w.lon) macros["LON"] = fixed(*w.lon, 8);
  if (w.heading) macros["HDG"] = fixed(*w.heading, 1);

  std::vector<Poke> out;
  std::string generic = "x=" + fixed(w.x, 1) + ",y=" + fixed(w.y, 1);
  if (w.lat && w.lon) generic += ",lat=" + fixed(*w.lat, 8) + ",lon=" + fixed(*w.lon, 8);
  generic += ",vname=" + w.active + ",counter=" + std::to_string(++generic_[side]);
  out.push_back(
      typedPoke(side == kLeft ? "MVIEWER_LCLICK" : "MVIEWER_RCLICK", "\"" + generic + "\""));
  for (const Entry& e : entries_[side]) {
    if (e.var.empty()) continue;
    if (!e.key.empty() && (e.key != selected || selected == "no-action")) continue;
    out.push_back(typedPoke(expandMacros(e.var, macros), expandMacros(e.value, macros)));
  }
  ++counters_[side];
  return out;
}

// ---- commander ----

bool Commander::add(const std::string& spec, std::string& why) {
  Cmd c;
  bool has_value = false;
  for (const std::string& raw : parseStringQ(spec, ',')) {
    std::string part = stripBlankEnds(raw);
    const std::string name = tolower(stripBlankEnds(biteString(part, '=')));
    const std::string value = stripBlankEnds(part);
    if (name == "label")
      c.label = value;
    else if (name == "var")
      c.var = value;
    else if (name == "sval")
      c.value = stripQuotes(value), has_value = true;
    else if (name == "dval") {
      double d = 0;
      if (!setDoubleOnString(d, value)) {
        why = "dval is not a number: " + value;
        return false;
      }
      c.value = value, c.numeric = true, has_value = true;
    } else if (name == "receivers") {
      for (const std::string& r : parseString(value, ':'))
        if (!stripBlankEnds(r).empty()) c.receivers.push_back(stripBlankEnds(r));
    } else if (name == "color") {
      c.color = value;
    } else {
      why = "unknown cmd field: " + name;
      return false;
    }
  }
  if (c.label.empty() || c.var.empty() || !has_value || c.receivers.empty()) {
    why = "a cmd needs label, var, sval or dval, and receivers";
    return false;
  }
  cmds_.push_back(std::move(c));
  return true;
}

std::vector<std::string> Commander::receiversOf(const Cmd& c,
                                                const std::vector<std::string>& vehicles) const {
  std::vector<std::string> out;
  for (const std::string& r : c.receivers) {
    if (r == "$(VNAMES)" || r == "$[VNAMES]")
      out.insert(out.end(), vehicles.begin(), vehicles.end());
    else
      out.push_back(r);
  }
  return out;
}

std::vector<std::string> Commander::labels(const std::string& receiver,
                                           const std::vector<std::string>& vehicles) const {
  std::vector<std::string> out;
  for (const Cmd& c : cmds_) {
    const auto rs = receiversOf(c, vehicles);
    if (std::find(rs.begin(), rs.end(), receiver) != rs.end() &&
        std::find(out.begin(), out.end(), c.label) == out.end())
      out.push_back(c.label);
  }
  return out;
}

std::vector<Poke> Commander::press(const std::string& label, const std::string& receiver,
                                   const std::vector<std::string>& vehicles) const {
  std::vector<Poke> out;
  for (const Cmd& c : cmds_) {
    const auto rs = receiversOf(c, vehicles);
    if (c.label != label || std::find(rs.begin(), rs.end(), receiver) == rs.end()) continue;
    std::string var = c.var;
    if (MOOSStrCmp(receiver, "all"))
      var += "_ALL";
    else if (!MOOSStrCmp(receiver, "shore") && !MOOSStrCmp(receiver, "shoreside"))
      var += "_" + toupper(receiver);
    Poke p;
    p.var = var;
    p.value = c.value;
    p.numeric = c.numeric;
    if (c.numeric) setDoubleOnString(p.number, c.value);
    out.push_back(p);
  }
  return out;
}
