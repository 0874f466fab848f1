#include "MBUtils.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

std::vector<std::string> parseString(const std::string& str, char separator) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t pos = str.find(separator, start);
    if (pos == std::string::npos) {
      out.push_back(str.substr(start));
      break;
    }
    out.push_back(str.substr(start, pos - start));
    start = pos + 1;
  }
  return out;
}

std::vector<std::string> parseString(const std::string& str, const std::string& separator) {
  if (separator.empty()) return {str};
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t pos = str.find(separator, start);
    if (pos == std::string::npos) {
      out.push_back(str.substr(start));
      break;
    }
    out.push_back(str.substr(start, pos - start));
    start = pos + separator.size();
  }
  return out;
}

void addUnique(std::vector<std::string>& names, const std::string& name) {
  if (!name.empty() && std::find(names.begin(), names.end(), name) == names.end())
    names.push_back(name);
}

std::vector<std::string> parseStringQ(const std::string& str, char separator) {
  std::vector<std::string> out;
  std::string current;
  bool in_quote = false;
  int depth = 0;
  for (char c : str) {
    if (c == '"') in_quote = !in_quote;
    if (!in_quote) {
      if (c == '{' || c == '[' || c == '(') ++depth;
      if ((c == '}' || c == ']' || c == ')') && depth > 0) --depth;
    }
    if (c == separator && !in_quote && depth == 0) {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

std::string stripBlankEnds(const std::string& str) {
  const char* blanks = " \t\r\n";
  size_t b = str.find_first_not_of(blanks);
  if (b == std::string::npos) return "";
  size_t e = str.find_last_not_of(blanks);
  return str.substr(b, e - b + 1);
}

bool isQuoted(const std::string& str) {
  std::string s = stripBlankEnds(str);
  return s.size() >= 2 && s.front() == '"' && s.back() == '"';
}

std::string stripQuotes(const std::string& str) {
  std::string s = stripBlankEnds(str);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

std::string removeWhite(const std::string& str) {
  std::string out;
  out.reserve(str.size());
  for (char c : str)
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') out += c;
  return out;
}

std::string tolower(const std::string& str) {
  std::string out = str;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string toupper(const std::string& str) {
  std::string out = str;
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string biteString(std::string& str, char separator) {
  size_t pos = str.find(separator);
  if (pos == std::string::npos) {
    std::string all;
    all.swap(str);
    return all;
  }
  std::string front = str.substr(0, pos);
  str.erase(0, pos + 1);
  return front;
}

std::string biteStringX(std::string& str, char separator) {
  std::string front = stripBlankEnds(biteString(str, separator));
  str = stripBlankEnds(str);
  return front;
}

std::string rbiteString(std::string& str, char separator) {
  size_t pos = str.rfind(separator);
  if (pos == std::string::npos) {
    std::string all;
    all.swap(str);
    return all;
  }
  std::string back = str.substr(pos + 1);
  str.erase(pos);
  return back;
}

bool isNumber(const std::string& str, bool blanks_allowed) {
  std::string s = blanks_allowed ? stripBlankEnds(str) : str;
  if (s.empty()) return false;
  const char* begin = s.c_str();
  char* end = nullptr;
  std::strtod(begin, &end);
  if (end != begin + s.size()) return false;
  // strtod accepts "inf", "nan" and hex floats; MOOS users mean plain decimal numbers.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E'))
      return false;
  return true;
}

bool isBoolean(const std::string& str) {
  std::string s = tolower(stripBlankEnds(str));
  return s == "true" || s == "false";
}

bool strBegins(const std::string& str, const std::string& prefix, bool case_sensitive) {
  if (prefix.size() > str.size()) return false;
  if (case_sensitive) return str.compare(0, prefix.size(), prefix) == 0;
  return tolower(str.substr(0, prefix.size())) == tolower(prefix);
}

bool strEnds(const std::string& str, const std::string& suffix, bool case_sensitive) {
  if (suffix.size() > str.size()) return false;
  std::string tail = str.substr(str.size() - suffix.size());
  return case_sensitive ? tail == suffix : tolower(tail) == tolower(suffix);
}

bool strContains(const std::string& str, const std::string& part) {
  return str.find(part) != std::string::npos;
}

bool strContainsWhite(const std::string& str) {
  return str.find_first_of(" \t") != std::string::npos;
}

std::string findReplace(const std::string& str, const std::string& before,
                        const std::string& after) {
  if (before.empty()) return str;
  std::string out;
  size_t start = 0;
  while (true) {
    size_t pos = str.find(before, start);
    if (pos == std::string::npos) break;
    out.append(str, start, pos - start);
    out += after;
    start = pos + before.size();
  }
  out.append(str, start, std::string::npos);
  return out;
}

bool MOOSStrCmp(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string doubleToString(double value, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", precision, value);
  return buf;
}

std::string doubleToStringX(double value, int precision) {
  std::string s = doubleToString(value, precision);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string intToString(long long value) { return std::to_string(value); }
std::string uintToString(unsigned long long value) { return std::to_string(value); }
std::string boolToString(bool value) { return value ? "true" : "false"; }

bool setBooleanOnString(bool& result, const std::string& str) {
  std::string s = tolower(stripBlankEnds(str));
  if (s == "true" || s == "yes" || s == "on" || s == "1") {
    result = true;
    return true;
  }
  if (s == "false" || s == "no" || s == "off" || s == "0") {
    result = false;
    return true;
  }
  return false;
}

bool setDoubleOnString(double& result, const std::string& str) {
  if (!isNumber(str)) return false;
  result = std::atof(stripBlankEnds(str).c_str());
  return true;
}

bool setPosDoubleOnString(double& result, const std::string& str) {
  double v;
  if (!setDoubleOnString(v, str) || v <= 0) return false;
  result = v;
  return true;
}

bool setNonNegDoubleOnString(double& result, const std::string& str) {
  double v;
  if (!setDoubleOnString(v, str) || v < 0) return false;
  result = v;
  return true;
}

bool setIntOnString(int& result, const std::string& str) {
  std::string s = stripBlankEnds(str);
  int v;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return false;
  result = v;
  return true;
}

bool setUIntOnString(unsigned int& result, const std::string& str) {
  std::string s = stripBlankEnds(str);
  unsigned int v;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return false;
  result = v;
  return true;
}

bool setNonWhiteVarOnString(std::string& result, const std::string& str) {
  std::string s = stripBlankEnds(str);
  if (s.empty() || strContainsWhite(s)) return false;
  result = s;
  return true;
}

bool tokParse(const std::string& str, const std::string& token, char global_sep, char local_sep,
              std::string& value) {
  for (const std::string& pair : parseString(str, global_sep)) {
    size_t pos = pair.find(local_sep);
    if (pos == std::string::npos) continue;
    if (MOOSStrCmp(stripBlankEnds(pair.substr(0, pos)), token)) {
      value = stripBlankEnds(pair.substr(pos + 1));
      return true;
    }
  }
  return false;
}

bool tokParse(const std::string& str, const std::string& token, char global_sep, char local_sep,
              double& value) {
  std::string s;
  if (!tokParse(str, token, global_sep, local_sep, s) || !isNumber(s)) return false;
  value = std::atof(s.c_str());
  return true;
}

std::string tokStringParse(const std::string& str, const std::string& token, char global_sep,
                           char local_sep) {
  std::string value;
  tokParse(str, token, global_sep, local_sep, value);
  return value;
}

double tokDoubleParse(const std::string& str, const std::string& token, char global_sep,
                      char local_sep) {
  double value = 0;
  tokParse(str, token, global_sep, local_sep, value);
  return value;
}
