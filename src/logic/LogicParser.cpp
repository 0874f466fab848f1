#include "LogicParser.h"

#include <cctype>
#include <cstdlib>

#include "MBUtils.h"

namespace {

// Parse failures unwind to parse() as this; it never leaves the parser.
struct ParseFailure {
  LogicParseError error;
};

// Deep enough for any hand-written condition, shallow enough to keep the stack safe on
// hostile input.
constexpr int kMaxDepth = 200;

bool isWhite(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isOpChar(char c) { return c == '=' || c == '<' || c == '>' || c == '!'; }

std::unique_ptr<LogicNode> combine(LogicNode::Kind kind, std::unique_ptr<LogicNode> a,
                                   std::unique_ptr<LogicNode> b) {
  auto node = std::make_unique<LogicNode>();
  node->kind = kind;
  node->children.push_back(std::move(a));
  if (b) node->children.push_back(std::move(b));
  return node;
}

}  // namespace

LogicParseResult LogicParser::parse() {
  LogicParseResult result;
  try {
    skipWhite();
    if (m_pos == m_text.size()) fail(m_pos, "empty condition");
    std::unique_ptr<LogicNode> root;
    if (startsOperand()) {
      root = parseOr();
    } else {
      root = parseRelation(m_text.size());
    }
    skipWhite();
    if (m_pos != m_text.size()) fail(m_pos, "unexpected text; expected 'and', 'or' or the end");
    LogicCondition condition;
    condition.m_text = m_text;
    condition.m_root = std::move(root);
    result.condition = std::move(condition);
  } catch (const ParseFailure& failure) {
    result.error = failure.error;
  }
  return result;
}

std::unique_ptr<LogicNode> LogicParser::parseOr() {
  auto left = parseAnd();
  for (;;) {
    skipWhite();
    if (atKeyword("or")) {
      m_pos += 2;
    } else if (m_text.compare(m_pos, 2, "||") == 0) {
      m_pos += 2;
    } else {
      return left;
    }
    left = combine(LogicNode::Kind::Or, std::move(left), parseAnd());
  }
}

std::unique_ptr<LogicNode> LogicParser::parseAnd() {
  auto left = parseOperand();
  for (;;) {
    skipWhite();
    if (atKeyword("and")) {
      m_pos += 3;
    } else if (m_text.compare(m_pos, 2, "&&") == 0) {
      m_pos += 2;
    } else {
      return left;
    }
    left = combine(LogicNode::Kind::And, std::move(left), parseOperand());
  }
}

std::unique_ptr<LogicNode> LogicParser::parseOperand() {
  skipWhite();
  if (++m_depth > kMaxDepth) fail(m_pos, "expression nested too deeply");
  std::unique_ptr<LogicNode> node;
  if (m_pos < m_text.size() && m_text[m_pos] == '(') {
    node = parseGroup();
  } else if (m_pos < m_text.size() && m_text[m_pos] == '!') {
    ++m_pos;
    node = combine(LogicNode::Kind::Not, parseOperand(), nullptr);
  } else if (atKeyword("not")) {
    m_pos += 3;
    node = combine(LogicNode::Kind::Not, parseOperand(), nullptr);
  } else if (m_pos == m_text.size()) {
    fail(m_pos, "expected '(' but the condition ended");
  } else {
    fail(m_pos, "expected '(': each operand of and/or/not must be in parentheses");
  }
  --m_depth;
  return node;
}

std::unique_ptr<LogicNode> LogicParser::parseGroup() {
  const size_t open = m_pos++;
  skipWhite();
  std::unique_ptr<LogicNode> inner;
  if (startsOperand()) {
    inner = parseOr();
    skipWhite();
  } else {
    const size_t end = relationEnd();
    if (end == std::string::npos) fail(open, "this '(' is never closed");
    inner = parseRelation(end);
  }
  if (m_pos >= m_text.size() || m_text[m_pos] != ')') {
    fail(m_pos, m_pos >= m_text.size()
                    ? "expected ')' to close the '(' at column " + std::to_string(open + 1)
                    : "expected ')'");
  }
  ++m_pos;
  return inner;
}

std::unique_ptr<LogicNode> LogicParser::parseRelation(size_t end) {
  skipWhite(m_pos, end);
  const size_t var_begin = m_pos;
  while (m_pos < end && !isWhite(m_text[m_pos]) && !isOpChar(m_text[m_pos])) {
    const char c = m_text[m_pos];
    if (c == '(' || c == ')' || c == '"') fail(m_pos, std::string("unexpected '") + c + "'");
    ++m_pos;
  }
  if (m_pos == var_begin) fail(m_pos, "expected a variable name");
  auto node = std::make_unique<LogicNode>();
  Relation& rel = node->relation;
  rel.var = m_text.substr(var_begin, m_pos - var_begin);

  skipWhite(m_pos, end);
  static const std::pair<const char*, RelationOp> kOps[] = {
      {"==", RelationOp::ModeMatch},    {"!=", RelationOp::NotEqual}, {"<=", RelationOp::LessEqual},
      {">=", RelationOp::GreaterEqual}, {"=", RelationOp::Equal},     {"<", RelationOp::Less},
      {">", RelationOp::Greater}};
  bool have_op = false;
  for (const auto& [text, op] : kOps) {
    const size_t len = std::char_traits<char>::length(text);
    if (m_pos + len <= end && m_text.compare(m_pos, len, text) == 0) {
      rel.op = op;
      m_pos += len;
      have_op = true;
      break;
    }
  }
  if (!have_op)
    fail(m_pos, "expected a relation (=, ==, !=, <, <=, >, >=) after '" + rel.var + "'");

  skipWhite(m_pos, end);
  size_t value_end = end;
  while (value_end > m_pos && isWhite(m_text[value_end - 1])) --value_end;
  if (m_pos == value_end) fail(m_pos, "expected a value after '" + relationOpText(rel.op) + "'");
  const std::string value = m_text.substr(m_pos, value_end - m_pos);
  const size_t value_pos = m_pos;
  m_pos = end;

  if (value.front() == '"') {
    if (value.size() < 2 || value.back() != '"' || value.find('"', 1) != value.size() - 1) {
      fail(value_pos, "unterminated or malformed quoted value");
    }
    rel.literal = LogicValue(value.substr(1, value.size() - 2));
    return node;
  }
  if (strBegins(value, "$(")) {
    if (value.back() != ')') fail(value_pos, "expected ')' to close '$('");
    const std::string other = stripBlankEnds(value.substr(2, value.size() - 3));
    if (other.empty() || strContainsWhite(other) || other.find_first_of("()$") != std::string::npos)
      fail(value_pos + 2, "expected a variable name inside $( )");
    rel.rhs_var = other;
    return node;
  }
  const size_t bad = value.find_first_of("()\"=<>");
  if (bad != std::string::npos) {
    fail(value_pos + bad, std::string("unexpected '") + value[bad] +
                              "' in a value (quote it, or put each operand of and/or in "
                              "parentheses)");
  }
  if (isNumber(value, false)) {
    rel.literal = LogicValue(std::strtod(value.c_str(), nullptr));
  } else {
    rel.literal = LogicValue(value);
  }
  return node;
}

size_t LogicParser::relationEnd() const {
  bool quoted = false;
  int depth = 0;
  for (size_t i = m_pos; i < m_text.size(); ++i) {
    const char c = m_text[i];
    if (c == '"') {
      quoted = !quoted;
    } else if (quoted) {
      continue;
    } else if (c == '$' && i + 1 < m_text.size() && m_text[i + 1] == '(') {
      ++depth;
      ++i;
    } else if (c == ')') {
      if (depth == 0) return i;
      --depth;
    }
  }
  return std::string::npos;
}

bool LogicParser::startsOperand() const {
  if (m_pos >= m_text.size()) return false;
  const char c = m_text[m_pos];
  if (c == '(') return true;
  if (c == '!') return m_pos + 1 >= m_text.size() || m_text[m_pos + 1] != '=';
  return atKeyword("not");
}

bool LogicParser::atKeyword(const char* word) const {
  const size_t len = std::char_traits<char>::length(word);
  if (m_pos + len > m_text.size()) return false;
  for (size_t i = 0; i < len; ++i)
    if (std::tolower(static_cast<unsigned char>(m_text[m_pos + i])) != word[i]) return false;
  // A keyword must stand alone: "notice = 1" is a relation on the variable "notice".
  if (m_pos + len == m_text.size()) return true;
  const char next = m_text[m_pos + len];
  return isWhite(next) || next == '(' || next == '!';
}

void LogicParser::skipWhite() { skipWhite(m_pos, m_text.size()); }

void LogicParser::skipWhite(size_t& pos, size_t end) const {
  while (pos < end && isWhite(m_text[pos])) ++pos;
}

void LogicParser::fail(size_t pos, const std::string& message) const {
  throw ParseFailure{LogicParseError{pos + 1, message}};
}
