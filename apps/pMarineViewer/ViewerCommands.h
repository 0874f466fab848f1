// What pMarineViewer posts when the user asks (users guide 45.2, 46.13-46.15): the on-screen
// buttons (button_one..button_twenty), the Action menu, the left/right mouse contexts with
// their macros, and the commander pop-up's cmd entries. Free of MOOS and of the page, so the
// macros and typing rules are unit-tested on their own.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

// One post. A value that is a number (and was not quoted) is posted as a double.
struct Poke {
  std::string var;
  std::string value;
  bool numeric = false;
  double number = 0;
  bool operator==(const Poke&) const = default;
};

// "VAR = value" (the first '=' splits); nothing without a variable name.
std::optional<Poke> parsePoke(const std::string& pair);
// The value with its typing decided: quotes removed (forcing a string), else a number is a
// double.
Poke typedPoke(const std::string& var, const std::string& raw_value);
// Replaces $[NAME], [$NAME], $(NAME) and ${NAME} by their values; unknown names stay.
std::string expandMacros(const std::string& text, const std::map<std::string, std::string>& values);

// button_one..button_twenty (or button_1..button_20): "<label> # VAR=val # VAR=val ..."; each
// line adds to its button (the order of label and pairs does not matter).
class ViewerButtons {
 public:
  struct Button {
    std::string label;
    std::vector<std::string> pairs;  // unexpanded "VAR=value"
  };
  // 1..20 for a button parameter name, nothing otherwise.
  static std::optional<int> index(const std::string& param);
  bool add(int index, const std::string& spec, std::string& why);
  const std::map<int, Button>& buttons() const { return buttons_; }
  // The posts of a click; [$BIX] counts every button click from 0, [$UTC] is `utc`.
  std::vector<Poke> press(int index, double utc);

 private:
  std::map<int, Button> buttons_;
  long clicks_ = 0;
};

// action = [menu_key=<key> #] VAR=val # VAR=val ...; action+ also ends a menu group.
class ViewerActions {
 public:
  struct Item {
    std::string key;  // "" when none
    Poke poke;
    bool separator_after = false;
  };
  bool add(const std::string& spec, bool separator_after, std::string& why);
  const std::vector<Item>& items() const { return items_; }
  // The posts of choosing item `i`: every item with its key, or just it without one.
  std::vector<Poke> choose(size_t i) const;

 private:
  std::vector<Item> items_;
};

// left_context[<key>] = VAR = value, right_context[...]: a click posts MVIEWER_LCLICK /
// MVIEWER_RCLICK, every entry without a key, and the entries of the selected key.
struct ClickInfo {
  double x = 0, y = 0;
  std::optional<double> lat, lon;
  std::string active;             // active vehicle
  std::string closest;            // vehicle nearest the click
  std::optional<double> heading;  // from the active vehicle to the click
  double utc = 0;
};

class ClickContexts {
 public:
  enum Side { kLeft = 0, kRight = 1 };
  // `spec` without '=' only declares the key (Bravo's `left_context = return_point`).
  bool add(Side side, const std::string& key, const std::string& spec, std::string& why);
  void setIndexStart(Side side, long start) { counters_[side] = start; }
  // The menu keys of a side, in the order first given ("" left out).
  std::vector<std::string> keys(Side side) const;
  // The posts of a click with context `selected` ("" or "no-action": the keyless ones only).
  std::vector<Poke> click(Side side, const std::string& selected, const ClickInfo& where);

 private:
  struct Entry {
    std::string key, var, value;
  };
  std::vector<Entry> entries_[2];
  long counters_[2] = {0, 0};  // [$IX] left, [$BIX] right
  long generic_[2] = {0, 0};   // MVIEWER_*CLICK's counter
};

// cmd = label=<l>, var=<v>, sval=<s> | dval=<d>, receivers=<r:r:...>[, color=<c>]
// A receiver "all" posts <VAR>_ALL, "shore"/"shoreside" posts <VAR>, a vehicle posts
// <VAR>_<NAME>; $(VNAMES) in receivers stands for every vehicle known at the click.
class Commander {
 public:
  struct Cmd {
    std::string label, var, value, color;
    bool numeric = false;
    std::vector<std::string> receivers;
  };
  bool add(const std::string& spec, std::string& why);
  const std::vector<Cmd>& cmds() const { return cmds_; }
  // Labels in order first given, for one receiver.
  std::vector<std::string> labels(const std::string& receiver,
                                  const std::vector<std::string>& vehicles) const;
  std::vector<Poke> press(const std::string& label, const std::string& receiver,
                          const std::vector<std::string>& vehicles) const;

 private:
  std::vector<std::string> receiversOf(const Cmd& c,
                                       const std::vector<std::string>& vehicles) const;
  std::vector<Cmd> cmds_;
};
