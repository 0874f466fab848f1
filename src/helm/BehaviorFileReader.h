// Reader for the .bhv behavior-file language (users guide §6.2-6.4, ch. 7).
#pragma once

#include <string>

#include "BehaviorFile.h"

// Adds what it reads to a BehaviorFile, so several files read "almost as if they were one".
// Problems (file:line) are collected rather than thrown: a bad line is reported and
// skipped, and the caller decides whether the helm may run.
class BehaviorFileReader {
 public:
  explicit BehaviorFileReader(BehaviorFile& out) : m_out(out) {}
  // False (with a problem recorded) when the file cannot be opened.
  bool readFile(const std::string& path);
  void readText(const std::string& text, const std::string& name);

 private:
  // Ignored: a `{ ... }` block with no `Behavior =` line before it, as a commented-out
  // header leaves one (m2_berta's `//Behavior = BHV_AvoidCollision`); the original skips it.
  enum class Block { None, ExpectBehaviorOpen, Behavior, ExpectModeOpen, Mode, Ignored };
  void handleLine(const std::string& line, const SourceLine& at);
  void handleTopLevel(const std::string& line, const SourceLine& at);
  void handleInitialize(std::string rest, bool deferred, const SourceLine& at);
  void handleSet(std::string rest, const SourceLine& at);
  void handleModeLine(const std::string& line, const SourceLine& at);
  void problem(const SourceLine& at, const std::string& message);

  BehaviorFile& m_out;
  Block m_block = Block::None;
  SourceLine m_block_start;
};
