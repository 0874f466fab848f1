// Recursive-descent parser behind LogicCondition::parse().
#pragma once

#include <memory>
#include <string>

#include "LogicCondition.h"
#include "LogicNode.h"

class LogicParser {
 public:
  explicit LogicParser(std::string text) : m_text(std::move(text)) {}
  LogicParseResult parse();

 private:
  std::unique_ptr<LogicNode> parseOr();
  std::unique_ptr<LogicNode> parseAnd();
  std::unique_ptr<LogicNode> parseOperand();
  std::unique_ptr<LogicNode> parseGroup();
  // Parses the relation in [m_pos, end) and leaves m_pos at end.
  std::unique_ptr<LogicNode> parseRelation(size_t end);
  // Position of the ')' closing the relation that starts at m_pos (npos when missing),
  // stepping over quoted text and $( ) references.
  size_t relationEnd() const;
  bool startsOperand() const;
  bool atKeyword(const char* word) const;
  void skipWhite();
  void skipWhite(size_t& pos, size_t end) const;
  [[noreturn]] void fail(size_t pos, const std::string& message) const;

  std::string m_text;
  size_t m_pos = 0;
  int m_depth = 0;
};
