// The macro definitions of one nsplug run (essentials.md §2.5, §2.6) and the expansion of
// `$(NAME)`, `%(NAME)`, `$(NAME=DFLT)` and `$(NAME:=DFLT)` in a line of text.
#pragma once

#include <map>
#include <optional>
#include <string>

class MacroTable {
 public:
  // Stored for a macro defined without a value (`#define X`, bare `X` on the command line):
  // it expands to nothing but still counts as a value in `#ifdef X`.
  static constexpr const char* kDefinedMarker = "<defined>";

  // Defines or replaces `name`; returns the previous value, if there was one.
  std::optional<std::string> define(const std::string& name, const std::string& value);
  bool isDefined(const std::string& name) const;
  // The stored value (the marker for a bare definition), or nothing if undefined.
  std::optional<std::string> find(const std::string& name) const;
  // The stored value, or "" if undefined: what `#ifdef` conditions compare.
  std::string valueOrEmpty(const std::string& name) const;
  // True if `name` has a value that expands to something or is the marker.
  bool hasValue(const std::string& name) const;

  struct Expansion {
    std::string text;
    // False if `$(` or `%(` is still in the text: an undefined macro, a self-reference
    // that hit the substitution limit, or a literal `$(` the user wrote.
    bool complete = true;
  };
  // Substitutes repeatedly until a pass changes nothing, so values may refer to other
  // macros, which are resolved with the definitions of the moment (late binding).
  Expansion expand(const std::string& line) const;

 private:
  std::optional<std::string> resolve(const std::string& body, bool upper) const;

  std::map<std::string, std::string> macros_;
};
