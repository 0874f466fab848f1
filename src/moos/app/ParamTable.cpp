#include "ParamTable.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "MBUtils.h"

namespace {

std::string rangeText(double min, double max) {
  return "double [" + doubleToStringX(min, 6) + "," + doubleToStringX(max, 6) + "]";
}

}  // namespace

ParamTable& ParamTable::push(ParamSpec spec) {
  // A second declaration of a name replaces the first, so a framework default can be
  // re-declared by an app with its own default and doc.
  for (ParamSpec& s : specs_)
    if (MOOSStrCmp(s.name, spec.name)) {
      s = std::move(spec);
      return *this;
    }
  specs_.push_back(std::move(spec));
  return *this;
}

ParamTable& ParamTable::add(const std::string& name, bool& target, const std::string& doc) {
  return push({name, ParamType::Bool, "bool", boolToString(target), doc, false,
               [&target](const std::string& v, std::string& why) {
                 if (setBooleanOnString(target, v)) return true;
                 why = "expected true or false";
                 return false;
               }});
}

ParamTable& ParamTable::add(const std::string& name, int& target, const std::string& doc) {
  return push({name, ParamType::Int, "int", intToString(target), doc, false,
               [&target](const std::string& v, std::string& why) {
                 if (setIntOnString(target, v)) return true;
                 why = "expected an integer";
                 return false;
               }});
}

ParamTable& ParamTable::add(const std::string& name, double& target, const std::string& doc) {
  return push({name, ParamType::Double, "double", doubleToStringX(target, 6), doc, false,
               [&target](const std::string& v, std::string& why) {
                 if (setDoubleOnString(target, v)) return true;
                 why = "expected a number";
                 return false;
               }});
}

ParamTable& ParamTable::add(const std::string& name, double& target, double min, double max,
                            const std::string& doc) {
  return push({name, ParamType::Double, rangeText(min, max), doubleToStringX(target, 6), doc, false,
               [&target, min, max](const std::string& v, std::string& why) {
                 double d = 0;
                 if (!setDoubleOnString(d, v)) {
                   why = "expected a number";
                   return false;
                 }
                 if (d < min || d > max) {
                   why = "expected a number in [" + doubleToStringX(min, 6) + "," +
                         doubleToStringX(max, 6) + "]";
                   return false;
                 }
                 target = d;
                 return true;
               }});
}

ParamTable& ParamTable::add(const std::string& name, std::string& target, const std::string& doc) {
  return push({name, ParamType::String, "string", target, doc, false,
               [&target](const std::string& v, std::string&) {
                 target = v;
                 return true;
               }});
}

ParamTable& ParamTable::add(const std::string& name, std::vector<std::string>& target,
                            const std::string& doc) {
  std::string shown;
  for (const std::string& s : target) shown += (shown.empty() ? "" : ",") + s;
  return push({name, ParamType::StringList, "string list", shown, doc, true,
               [&target](const std::string& v, std::string&) {
                 for (const std::string& part : parseString(v, ','))
                   if (std::string s = stripBlankEnds(part); !s.empty()) target.push_back(s);
                 return true;
               }});
}

ParamTable& ParamTable::add(const std::string& name, const std::string& type_text,
                            const std::string& default_text, const std::string& doc,
                            Handler handler, bool repeatable) {
  return push(
      {name, ParamType::Custom, type_text, default_text, doc, repeatable, std::move(handler)});
}

ParamTable& ParamTable::addKeyed(const std::string& name, const std::string& type_text,
                                 const std::string& doc, KeyedHandler handler) {
  ParamSpec spec{name, ParamType::Custom, type_text, "none", doc, true, nullptr};
  spec.keyed = true;
  spec.apply_keyed = std::move(handler);
  return push(std::move(spec));
}

ParamTable& ParamTable::keepQuotes() {
  if (!specs_.empty()) specs_.back().keep_quotes = true;
  return *this;
}

const ParamSpec* ParamTable::find(const std::string& name) const {
  const std::string family = name.substr(0, name.find_first_of(":["));
  for (const ParamSpec& s : specs_)
    if (MOOSStrCmp(s.name, name) || (s.keyed && MOOSStrCmp(s.name, family))) return &s;
  return nullptr;
}

std::vector<std::string> ParamTable::apply(const std::vector<ConfigParam>& block,
                                           const MissionFile& file,
                                           const ParamTable* also_known) const {
  std::vector<std::string> warnings;
  std::map<std::string, int> first_line;  // lower-cased name -> line it was first set
  for (const ConfigParam& p : block) {
    const ParamSpec* spec = find(p.name);
    if (!spec) {
      if (also_known && also_known->find(p.name)) continue;
      warnings.push_back(file.where(p.line) + ": unknown parameter '" + p.name + "'");
      continue;
    }
    std::string key = tolower(spec->name);
    if (!spec->repeatable) {
      auto [it, fresh] = first_line.emplace(key, p.line);
      if (!fresh) {
        warnings.push_back(file.where(p.line) + ": '" + p.name + "' already set on line " +
                           std::to_string(it->second) + "; this line is ignored");
        continue;
      }
    }
    std::string why;
    const std::string& value = spec->keep_quotes ? p.quoted_value : p.value;
    // `name:key` (pEchoVar's flip:1) or `name[key]` (pMarineViewer's left_context[return]).
    const size_t colon = p.name.find_first_of(":[");
    std::string member = colon == std::string::npos ? "" : p.name.substr(colon + 1);
    if (colon != std::string::npos && p.name[colon] == '[' && !member.empty() &&
        member.back() == ']')
      member.pop_back();
    const bool ok = spec->keyed ? spec->apply_keyed && spec->apply_keyed(member, value, why)
                                : spec->apply && spec->apply(value, why);
    if (!ok)
      warnings.push_back(file.where(p.line) + ": bad value for '" + p.name + "': '" + value + "'" +
                         (why.empty() ? "" : " (" + why + ")"));
  }
  return warnings;
}

std::string ParamTable::exampleLines() const {
  size_t width = 0;
  for (const ParamSpec& s : specs_)
    width = std::max(width, s.shownName().size() + 3 + s.default_text.size());
  std::ostringstream out;
  for (const ParamSpec& s : specs_) {
    std::string assign = s.shownName() + " = " + s.default_text;
    out << "  " << assign << std::string(width - assign.size() + 2, ' ') << "// " << s.doc << "\n";
  }
  return out.str();
}

std::string ParamTable::helpText() const {
  std::ostringstream out;
  for (const ParamSpec& s : specs_) {
    out << "  " << s.shownName() << "  (" << s.type_text;
    if (!s.default_text.empty()) out << ", default " << s.default_text;
    if (s.repeatable) out << ", repeatable";
    out << ")\n      " << s.doc << "\n";
  }
  return out.str();
}
