#include "BehaviorFileReader.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "MBUtils.h"

namespace {

// Removes a `//` comment, leaving `//` inside double quotes alone.
std::string stripComment(const std::string& line) {
  bool quoted = false;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (!quoted && line[i] == '/' && line[i + 1] == '/') return line.substr(0, i);
  }
  return line;
}

// The first word of a line, lower-cased, and the rest after it.
std::string keyword(const std::string& line, std::string& rest) {
  size_t end = 0;
  while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end])) &&
         line[end] != '=')
    ++end;
  rest = stripBlankEnds(line.substr(end));
  return tolower(line.substr(0, end));
}

}  // namespace

bool BehaviorFileReader::readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    problem(SourceLine{path, 0}, "cannot open behavior file");
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  readText(text.str(), path);
  return true;
}

void BehaviorFileReader::readText(const std::string& text, const std::string& name) {
  m_out.files.push_back(name);
  m_block = Block::None;
  std::istringstream in(text);
  std::string raw;
  SourceLine at{name, 0};
  while (std::getline(in, raw)) {
    ++at.line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = stripBlankEnds(stripComment(raw));
    if (!line.empty()) handleLine(line, at);
  }
  if (m_block != Block::None) problem(m_block_start, "block is never closed with '}'");
  m_block = Block::None;
}

void BehaviorFileReader::handleLine(const std::string& line, const SourceLine& at) {
  switch (m_block) {
    case Block::None:
      handleTopLevel(line, at);
      return;
    case Block::ExpectBehaviorOpen:
    case Block::ExpectModeOpen:
      if (line != "{") {
        problem(at, "expected '{' to open the block begun at line " +
                        std::to_string(m_block_start.line));
        m_block = Block::None;
        handleTopLevel(line, at);
        return;
      }
      m_block = m_block == Block::ExpectBehaviorOpen ? Block::Behavior : Block::Mode;
      return;
    case Block::Behavior: {
      if (line == "}") {
        m_block = Block::None;
        return;
      }
      if (line == "{") {
        problem(at, "unexpected '{' inside a behavior block");
        return;
      }
      std::string value = line;
      const std::string param = biteStringX(value, '=');
      if (line.find('=') == std::string::npos || param.empty() || strContainsWhite(param)) {
        problem(at, "expected 'parameter = value', got: " + line);
        return;
      }
      m_out.behaviors.back().params.push_back(BehaviorParam{param, value, at});
      return;
    }
    case Block::Mode:
      handleModeLine(line, at);
      return;
    case Block::Ignored:
      if (line == "}") m_block = Block::None;
      return;
  }
}

void BehaviorFileReader::handleTopLevel(const std::string& line, const SourceLine& at) {
  std::string rest;
  const std::string word = keyword(line, rest);
  if (word == "initialize") return handleInitialize(rest, false, at);
  if (word == "initialize_") return handleInitialize(rest, true, at);
  if (word == "set") return handleSet(rest, at);
  if (word == "behavior") {
    if (rest.empty() || rest[0] != '=') return problem(at, "expected 'Behavior = <type>'");
    std::string type = stripBlankEnds(rest.substr(1));
    bool opened = false;
    if (strEnds(type, "{")) {
      type = stripBlankEnds(type.substr(0, type.size() - 1));
      opened = true;
    }
    if (type.empty() || strContainsWhite(type))
      return problem(at, "expected a behavior type after 'Behavior ='");
    m_out.behaviors.push_back(BehaviorSpec{type, {}, at});
    m_block = opened ? Block::Behavior : Block::ExpectBehaviorOpen;
    m_block_start = at;
    return;
  }
  if (line == "{") {
    m_block = Block::Ignored;
    m_block_start = at;
    return;
  }
  if (line == "}") return problem(at, "'}' outside of any block");
  problem(at, "unknown entry (expected initialize, Behavior or set): " + line);
}

void BehaviorFileReader::handleInitialize(std::string rest, bool deferred, const SourceLine& at) {
  if (rest.empty()) return problem(at, "expected 'VAR = value' after initialize");
  for (const auto& pair : parseStringQ(rest, ',')) {
    std::string value = pair;
    const std::string var = biteStringX(value, '=');
    if (pair.find('=') == std::string::npos || var.empty() || strContainsWhite(var)) {
      problem(at, "expected 'VAR = value' in initialize, got: " + stripBlankEnds(pair));
      continue;
    }
    m_out.initializations.push_back(Initialization{var, value, deferred, at});
  }
}

void BehaviorFileReader::handleSet(std::string rest, const SourceLine& at) {
  bool opened = false;
  if (strEnds(rest, "{")) {
    rest = stripBlankEnds(rest.substr(0, rest.size() - 1));
    opened = true;
  }
  std::string value = rest;
  const std::string var = biteStringX(value, '=');
  if (rest.find('=') == std::string::npos || var.empty() || value.empty() ||
      strContainsWhite(var) || strContainsWhite(value)) {
    return problem(at, "expected 'set <MODE_VAR> = <value>'");
  }
  ModeDeclaration decl;
  decl.var = var;
  decl.value = value;
  decl.at = at;
  m_out.modes.push_back(decl);
  m_block = opened ? Block::Mode : Block::ExpectModeOpen;
  m_block_start = at;
}

void BehaviorFileReader::handleModeLine(const std::string& line, const SourceLine& at) {
  ModeDeclaration& decl = m_out.modes.back();
  if (line[0] == '}') {
    const std::string else_value = stripBlankEnds(line.substr(1));
    if (strContainsWhite(else_value)) problem(at, "the else-value must be a single word");
    decl.else_value = else_value;
    m_block = Block::None;
    return;
  }
  // A line "MODE = <parent>" naming the declared variable with a plain '=' places this
  // mode under a parent; every other line is a condition.
  std::string value = line;
  const std::string lhs = biteStringX(value, '=');
  const bool plain_equal = line.find("==") == std::string::npos &&
                           line.find("!=") == std::string::npos &&
                           line.find_first_of("<>") == std::string::npos;
  if (plain_equal && lhs == decl.var && !value.empty() && !strContainsWhite(value)) {
    if (!decl.parent.empty()) return problem(at, "a mode declaration has one parent line only");
    decl.parent = value;
    return;
  }
  decl.conditions.push_back(ConditionLine{line, at});
}

void BehaviorFileReader::problem(const SourceLine& at, const std::string& message) {
  m_out.problems.push_back(FileProblem{at, message});
}
