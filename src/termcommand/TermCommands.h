// uTermCommand's model (users guide ch. 62): the table of pre-set pokes from its `cmd` lines
//   cmd = <cue> --> <variable> --> <value>
// and the prompt a user types cues into: typing narrows the table to the cues that start
// with what was typed, TAB completes the longest common prefix, a typed cue that names one
// command marks it "<-- SELECT", ENTER posts it and adds it to the history, the up and down
// arrows walk the history. The value is typed as uPokeDB types it (a number is a double,
// anything else or anything in quotes a string); strings are shown in quotes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "PokeRequest.h"

class TermCommands {
 public:
  struct Command {
    std::string cue, var, value;  // value as written, quotes kept
    PokeRequest poke;
  };

  // One cmd line; false with `why` when it is not "cue --> var --> value". A cue given twice
  // keeps the later mapping.
  bool add(const std::string& spec, std::string& why);
  const std::vector<Command>& commands() const { return commands_; }

  // Keys as a terminal sends them (arrows as ESC [ A / ESC [ B, split anywhere). Returns the
  // commands to post (ENTER on a selected cue).
  std::vector<Command> type(const std::string& keys);
  const std::string& input() const { return input_; }
  // The commands whose cue starts with the input, in the order given.
  std::vector<const Command*> matches() const;
  // The command the input names exactly, when there is one.
  const Command* selected() const;
  const std::vector<std::string>& history() const { return history_; }

  // The console: the table of matching commands, then the prompt.
  std::string screen() const;

 private:
  void key(char c, std::vector<Command>& posts);
  void complete();

  std::vector<Command> commands_;
  std::string input_;
  std::vector<std::string> history_;
  size_t history_at_ = 0;  // == history_.size(): not walking the history
  std::string escape_;     // an escape sequence still coming
};
