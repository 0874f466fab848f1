// String helpers in the style MOOS-IvP code is written in: comma-separated param=value
// strings, bite/parse, numeric checks. Names follow the original MBUtils so that code
// written from the users guide compiles against them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

std::vector<std::string> parseString(const std::string& str, char separator);
std::vector<std::string> parseString(const std::string& str, const std::string& separator);
// Like parseString, but separators inside double quotes or inside {}, [] or () pairs do not split.
std::vector<std::string> parseStringQ(const std::string& str, char separator);
// Appends `name` to `names` unless it is empty or already there: a list of variable names in
// the order they were first met.
void addUnique(std::vector<std::string>& names, const std::string& name);

std::string stripBlankEnds(const std::string& str);
std::string stripQuotes(const std::string& str);
bool isQuoted(const std::string& str);
std::string removeWhite(const std::string& str);
std::string tolower(const std::string& str);
std::string toupper(const std::string& str);

// Returns the part of str before the first separator and leaves the rest (after it) in
// str; without a separator, returns all of str and leaves str empty.
std::string biteString(std::string& str, char separator);
// biteString with blank ends stripped from both parts.
std::string biteStringX(std::string& str, char separator);
// Same as biteString, splitting at the last separator; returns the part after it.
std::string rbiteString(std::string& str, char separator);

bool isNumber(const std::string& str, bool blanks_allowed = true);
bool isBoolean(const std::string& str);
bool strBegins(const std::string& str, const std::string& prefix, bool case_sensitive = true);
bool strEnds(const std::string& str, const std::string& suffix, bool case_sensitive = true);
bool strContains(const std::string& str, const std::string& part);
bool strContainsWhite(const std::string& str);
std::string findReplace(const std::string& str, const std::string& before, const std::string& after);
bool MOOSStrCmp(const std::string& a, const std::string& b);  // case-insensitive equality

// Formatting: fixed notation with `precision` decimals; the X variants drop trailing zeros.
std::string doubleToString(double value, int precision = 5);
std::string doubleToStringX(double value, int precision = 5);
std::string intToString(long long value);
std::string uintToString(unsigned long long value);
std::string boolToString(bool value);

// setXOnString: parse str into result; return false (leaving result alone) if it does not parse.
bool setBooleanOnString(bool& result, const std::string& str);
bool setDoubleOnString(double& result, const std::string& str);
bool setPosDoubleOnString(double& result, const std::string& str);     // > 0
bool setNonNegDoubleOnString(double& result, const std::string& str);  // >= 0
bool setIntOnString(int& result, const std::string& str);
bool setUIntOnString(unsigned int& result, const std::string& str);
bool setNonWhiteVarOnString(std::string& result, const std::string& str);

// tokParse("a=1,b=2", "b", ',', '=', out) looks up the value of a token in a
// separator-joined list of left=right pairs; the token name is compared case-insensitively.
bool tokParse(const std::string& str, const std::string& token, char global_sep, char local_sep,
              std::string& value);
bool tokParse(const std::string& str, const std::string& token, char global_sep, char local_sep,
              double& value);
std::string tokStringParse(const std::string& str, const std::string& token, char global_sep,
                           char local_sep);
double tokDoubleParse(const std::string& str, const std::string& token, char global_sep,
                      char local_sep);
