#include "MissionFile.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "MBUtils.h"

namespace {

// A value may itself hold ${...} and is expanded again, so `define: A = ${A}` would loop
// forever (and `define: A = x${A}` grow without end); a line stops expanding here.
constexpr int kMaxExpansionsPerLine = 64;

// Drops a `//` comment unless it sits inside the first pair of double quotes, which is
// removed (the original's "verbatim quoting").
std::string stripComment(const std::string& line) {
  size_t q1 = line.find('"');
  size_t q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
  if (q2 != std::string::npos) {
    size_t before = line.substr(0, q1).find("//");
    if (before != std::string::npos) return line.substr(0, before);
    std::string out = line.substr(0, q1) + line.substr(q1 + 1, q2 - q1 - 1);
    std::string rest = line.substr(q2 + 1);
    size_t c = rest.find("//");
    return out + (c == std::string::npos ? rest : rest.substr(0, c));
  }
  size_t c = line.find("//");
  return c == std::string::npos ? line : line.substr(0, c);
}

// Keeps double quotes; comments inside the first quoted pair stay as in stripComment.
std::string stripCommentKeepQuotes(const std::string& line) {
  size_t q1 = line.find('"');
  size_t q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
  if (q2 == std::string::npos || line.substr(0, q1).find("//") != std::string::npos)
    return stripComment(line);
  size_t c = line.find("//", q2 + 1);
  return c == std::string::npos ? line : line.substr(0, c);
}

}  // namespace

std::optional<MissionFile> MissionFile::load(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open mission file " + path;
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  MissionFile file;
  file.path_ = path;
  file.parse(text.str());
  return file;
}

MissionFile MissionFile::fromString(const std::string& text, const std::string& name) {
  MissionFile file;
  file.path_ = name;
  file.parse(text);
  return file;
}

void MissionFile::expandDefines(std::string& line,
                                const std::map<std::string, std::string>& defines, int number,
                                bool report) {
  // ${NAME}: the file's define: lines first, then the environment.
  int expansions = 0;
  for (size_t pos; (pos = line.find("${")) != std::string::npos;) {
    size_t end = line.find('}', pos);
    if (end == std::string::npos) break;
    if (++expansions > kMaxExpansionsPerLine) {
      if (report)
        problems_.push_back(where(number) + ": ${} expansion does not end (a define: that " +
                            "refers to itself?)");
      break;
    }
    std::string name = line.substr(pos + 2, end - pos - 2);
    std::string value;
    if (auto it = defines.find(name); it != defines.end()) {
      value = it->second;
    } else if (const char* env = std::getenv(name.c_str())) {
      value = env;
    } else {
      if (report)
        problems_.push_back(where(number) + ": no define: or environment value for ${" + name +
                            "}");
      value = name;
    }
    line.replace(pos, end - pos + 1, value);
  }
}

void MissionFile::parse(const std::string& text) {
  std::map<std::string, std::string> defines;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  Block* open = nullptr;  // block being read
  bool expect_brace = false;
  int header_line = 0;

  while (std::getline(in, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (size_t d = raw.find("define:"); d != std::string::npos) {
      std::string def = raw.substr(d + 7);
      std::string name = removeWhite(biteString(def, '='));
      if (!name.empty()) defines[name] = removeWhite(def);
    }
    std::string line = stripBlankEnds(stripComment(raw));
    expandDefines(line, defines, number, true);
    if (line.empty()) continue;
    // The line with its quotes, as written less the comment: what a drone's apps must read
    // (validLines), and the quoted form of a parameter's value.
    std::string kept = stripBlankEnds(stripCommentKeepQuotes(raw));
    expandDefines(kept, defines, number, false);
    valid_lines_.push_back(kept);

    if (expect_brace) {
      expect_brace = false;
      if (line[0] == '{') {
        blocks_.back().line = header_line;
        open = &blocks_.back();
        continue;
      }
      problems_.push_back(where(number) + ": expected '{' to open the ProcessConfig block of " +
                          blocks_.back().name + " (line " + std::to_string(header_line) + ")");
      blocks_.pop_back();
    }

    if (open && line[0] == '}') {
      open = nullptr;
      continue;
    }
    if (open && line[0] == '{') {
      problems_.push_back(where(number) + ": unexpected '{' inside the block of " + open->name +
                          ": missing '}'?");
      continue;
    }

    std::string compact = removeWhite(line);
    if (!open && strBegins(compact, "processconfig=", false)) {
      blocks_.push_back({compact.substr(14), 0, {}});
      expect_brace = true;
      header_line = number;
      continue;
    }

    size_t eq = line.find('=');
    if (eq == std::string::npos) {
      if (open && line.find_first_of("[]") == std::string::npos)
        problems_.push_back(where(number) + ": expected 'parameter = value' in the block of " +
                            open->name + ", got '" + line + "'");
      continue;
    }
    const size_t kept_eq = kept.find('=');
    ConfigParam p{stripBlankEnds(line.substr(0, eq)), stripBlankEnds(line.substr(eq + 1)),
                  number,
                  kept_eq == std::string::npos ? "" : stripBlankEnds(kept.substr(kept_eq + 1))};
    if (p.name.empty()) {
      problems_.push_back(where(number) + ": expected a parameter name before '='");
      continue;
    }
    all_.push_back(p);
    if (p.value.empty()) continue;  // `foo =` sets nothing, as in the original
    if (open)
      open->params.push_back(p);
    else
      globals_.push_back(p);
  }
  if (expect_brace) {
    problems_.push_back(where(header_line) + ": ProcessConfig = " + blocks_.back().name +
                        " has no '{' before the end of the file");
    blocks_.pop_back();
  }
  if (open) {
    problems_.push_back(where(open->line) + ": the block of " + open->name +
                        " is not closed with '}' before the end of the file");
    // The original treats an unterminated block as absent.
    for (size_t i = 0; i < blocks_.size(); ++i)
      if (&blocks_[i] == open) {
        blocks_.erase(blocks_.begin() + static_cast<long>(i));
        break;
      }
  }
}

std::optional<std::string> MissionFile::global(const std::string& name) const {
  std::string key = removeWhite(name);
  for (const ConfigParam& p : all_)
    if (MOOSStrCmp(removeWhite(p.name), key)) return removeWhite(p.value);
  return std::nullopt;
}

std::optional<double> MissionFile::globalDouble(const std::string& name) const {
  auto v = global(name);
  if (!v) return std::nullopt;
  if (v->empty()) return 0.0;
  if (v->find_first_not_of("0123456789.eE-+") != std::string::npos) return std::nullopt;
  return std::atof(v->c_str());
}

const MissionFile::Block* MissionFile::findBlock(const std::string& process) const {
  for (const Block& b : blocks_)
    if (MOOSStrCmp(b.name, process)) return &b;
  return nullptr;
}

bool MissionFile::hasBlock(const std::string& process) const {
  return findBlock(process) != nullptr;
}

std::vector<ConfigParam> MissionFile::block(const std::string& process) const {
  const Block* b = findBlock(process);
  return b ? b->params : std::vector<ConfigParam>{};
}

std::optional<std::string> MissionFile::blockValue(const std::string& process,
                                                   const std::string& name) const {
  if (const Block* b = findBlock(process))
    for (const ConfigParam& p : b->params)
      if (MOOSStrCmp(p.name, name)) return p.value;
  return std::nullopt;
}

std::vector<std::string> MissionFile::blockNames() const {
  std::vector<std::string> names;
  for (const Block& b : blocks_) names.push_back(b.name);
  return names;
}
