// An app's configuration parameters, declared once (name, type, default, one-line doc).
// The same table parses the app's ProcessConfig block, refuses unknown names and bad values
// with warnings that name the file and line, and prints the --example block and the
// parameter part of --help. Declare the table in the app's constructor, binding each entry
// to the member it sets; the member's value at that moment is the documented default.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "MissionFile.h"

enum class ParamType { Bool, Int, Double, String, StringList, Custom };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::String;
  std::string type_text;     // shown in help: "bool", "double [0,30]", "string"...
  std::string default_text;  // shown in --example and help
  std::string doc;           // one line
  bool repeatable = false;   // may appear on several lines (each one applied)
  // Applies one value; returns false with `why` set to refuse it.
  std::function<bool(const std::string& value, std::string& why)> apply;
  bool keep_quotes = false;  // gets ConfigParam::quoted_value (double quotes kept)
  // Keyed: the entry also takes names `name:<key>` (pEchoVar's `flip:1 = ...`) and
  // `name[<key>]` (pMarineViewer's `left_context[return] = ...`), and
  // apply_keyed gets the key ("" for the bare name) in place of `apply`.
  bool keyed = false;
  std::function<bool(const std::string& key, const std::string& value, std::string& why)>
      apply_keyed{};
  std::string shownName() const { return keyed ? name + ":<key>" : name; }
};

class ParamTable {
 public:
  using Handler = std::function<bool(const std::string& value, std::string& why)>;

  ParamTable& add(const std::string& name, bool& target, const std::string& doc);
  ParamTable& add(const std::string& name, int& target, const std::string& doc);
  ParamTable& add(const std::string& name, double& target, const std::string& doc);
  // A double that must lie in [min, max].
  ParamTable& add(const std::string& name, double& target, double min, double max,
                  const std::string& doc);
  ParamTable& add(const std::string& name, std::string& target, const std::string& doc);
  // Repeatable: every line appends (value lists such as uXMS's `var = A, B`).
  ParamTable& add(const std::string& name, std::vector<std::string>& target,
                  const std::string& doc);
  // Anything else: the handler parses and validates the value.
  ParamTable& add(const std::string& name, const std::string& type_text,
                  const std::string& default_text, const std::string& doc, Handler handler,
                  bool repeatable = false);
  // A repeatable family of names `name:<key>`, each line applied with its key.
  using KeyedHandler =
      std::function<bool(const std::string& key, const std::string& value, std::string& why)>;
  ParamTable& addKeyed(const std::string& name, const std::string& type_text,
                       const std::string& doc, KeyedHandler handler);

  // The entry added last gets its values with their double quotes kept, for values whose
  // quotes protect commas or force a string type (uTimerScript's events).
  ParamTable& keepQuotes();

  // Case-insensitive lookup; `name:<key>` finds a keyed entry.
  const ParamSpec* find(const std::string& name) const;
  const std::vector<ParamSpec>& specs() const { return specs_; }
  bool empty() const { return specs_.empty(); }

  // Applies a block in file order. Returns one warning per problem, each starting with
  // "file:line: ". Names neither in this table nor in `also_known` are unknown; a
  // non-repeatable name given twice keeps its first value.
  std::vector<std::string> apply(const std::vector<ConfigParam>& block, const MissionFile& file,
                                 const ParamTable* also_known = nullptr) const;

  // "  name = default   // doc" lines, aligned, for --example.
  std::string exampleLines() const;
  // "  name  (type, default D)\n      doc" entries for --help.
  std::string helpText() const;

 private:
  ParamTable& push(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};
