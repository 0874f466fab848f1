#include "MissionPreprocessor.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "MBUtils.h"
#include "NsplugCondition.h"

namespace {

// The original recurses until it crashes on a file that includes itself; we stop at a
// depth no real mission comes near and report the chain instead.
constexpr size_t kMaxIncludeDepth = 64;

// Directive recognition looks at a copy with tabs made spaces and blank ends stripped.
std::string recognitionCopy(const std::string& raw) {
  std::string copy = raw;
  std::replace(copy.begin(), copy.end(), '\t', ' ');
  return stripBlankEnds(copy);
}

std::string collapseSpaces(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != ' ' || out.empty() || out.back() != ' ') out += c;
  return out;
}

bool isDirective(const std::string& word) {
  return word == "#include" || word == "#define" || word == "#ifdef" || word == "#elseifdef" ||
         word == "#else" || word == "#ifndef" || word == "#endif";
}

bool readFile(const std::string& path, std::string& text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

}  // namespace

PreprocessResult MissionPreprocessor::run(const std::string& path,
                                          const std::string& display_name) {
  levels_.clear();
  out_.clear();
  try {
    processFile(path, {display_name, options_.tag, {}});
  } catch (const Abort&) {
    return {false, ""};
  }
  // Levels still open at the end are dropped silently, as in the original.
  return {true, out_};
}

void MissionPreprocessor::processFile(const std::string& path, const Source& source) {
  std::string text;
  if (!readFile(path, text)) {
    messages_.stream() << "Aborted: " << path << " cannot be opened. \n";
    throw Abort{};
  }
  processText(text, source);
}

void MissionPreprocessor::processText(const std::string& text, const Source& source) {
  std::string current_tag;
  int number = 0;
  size_t start = 0;
  // Splitting at LF only: the text after the last LF is a line too, so a file ending in
  // a newline contributes a final empty line.
  while (true) {
    size_t end = text.find('\n', start);
    std::string raw =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    ++number;
    std::string copy = recognitionCopy(raw);
    if (strBegins(copy, "<tag>")) {
      std::string tag = stripBlankEnds(copy.substr(5));
      if (tag.size() >= 2 && tag.front() == '<' && tag.back() == '>')
        tag = tag.substr(1, tag.size() - 2);
      current_tag = tag;
    } else if (source.tag) {
      // Inside a tagged section directives do not work: `#` lines are dropped.
      if (current_tag == *source.tag && (copy.empty() || copy[0] != '#')) emit(raw, number);
    } else {
      size_t space = copy.find(' ');
      std::string word = copy.substr(0, space);
      if (isDirective(word))
        directive(word, space == std::string::npos ? "" : stripBlankEnds(copy.substr(space)),
                  number, source);
      else if (emitting())
        emit(raw, number);
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

bool MissionPreprocessor::emitting() const {
  return std::all_of(levels_.begin(), levels_.end(), [](Level l) {
    return l == Level::IfdefTaken || l == Level::IfndefTaken || l == Level::ElseTake;
  });
}

void MissionPreprocessor::fail(const Source& source, int line, const std::string& reason) {
  messages_.directiveError(source.name, line, reason, source.includers);
  throw Abort{};
}

void MissionPreprocessor::directive(const std::string& word, const std::string& rest, int line,
                                    const Source& source) {
  if (word == "#include") {
    if (emitting()) include(rest, line, source);
  } else if (word == "#define") {
    if (emitting()) define(rest, line, source);
  } else if (word == "#ifdef") {
    levels_.push_back(ifdef(word, rest, line) ? Level::IfdefTaken : Level::IfdefPending);
  } else if (word == "#ifndef") {
    levels_.push_back(evaluateIfndef(rest, macros_) ? Level::IfndefTaken : Level::IfndefPending);
  } else if (word == "#elseifdef") {
    if (levels_.empty()) fail(source, line, "Dangling #elseifdef");
    Level& top = levels_.back();
    if (top == Level::IfdefTaken)
      top = Level::Done;
    else if (top == Level::IfdefPending)
      top = ifdef(word, rest, line) ? Level::IfdefTaken : Level::IfdefPending;
    else if (top != Level::Done)
      fail(source, line, "Dangling #elseifdef");
  } else if (word == "#else") {
    if (levels_.empty()) fail(source, line, "Dangling #else");
    Level& top = levels_.back();
    if (top == Level::IfdefTaken || top == Level::IfndefTaken)
      top = Level::ElseSkip;
    else if (top == Level::IfdefPending || top == Level::IfndefPending)
      top = Level::ElseTake;
  } else if (word == "#endif") {
    if (levels_.empty()) fail(source, line, "#endif detected with no open #ifdef or #ifndef");
    levels_.pop_back();
  }
}

bool MissionPreprocessor::ifdef(const std::string& word, const std::string& condition, int line) {
  IfdefCondition c = evaluateIfdef(condition, macros_);
  if (c.mixed_logic) {
    messages_.mixedLogic(line, word + " " + condition, options_.strict);
    if (options_.strict) throw Abort{};
  }
  return c.value;
}

void MissionPreprocessor::define(const std::string& rest, int line, const Source& source) {
  std::string args = collapseSpaces(rest);
  if (args.empty()) fail(source, line, "A #define line must have an argument");
  size_t space = args.find(' ');
  std::string name = args.substr(0, space);
  std::string value =
      space == std::string::npos ? MacroTable::kDefinedMarker : args.substr(space + 1);
  // `#define $(PORT) 9001` defines PORT.
  if (name.size() > 3 && strBegins(name, "$(") && name.back() == ')')
    name = name.substr(2, name.size() - 3);
  std::optional<std::string> old = macros_.define(name, value);
  if (old && *old != value) messages_.redefined(name, *old, value, line, source.name);
}

void MissionPreprocessor::include(const std::string& argument, int line, const Source& source) {
  std::string arg = stripBlankEnds(expandChecked(argument, line));
  std::optional<std::string> tag;
  size_t space = arg.rfind(' ');
  std::string last = space == std::string::npos ? arg : arg.substr(space + 1);
  if (last.size() >= 2 && last.front() == '<' && last.back() == '>') {
    tag = last.substr(1, last.size() - 2);
    arg = stripBlankEnds(space == std::string::npos ? "" : arg.substr(0, space));
  }
  if (arg.size() >= 2 && arg.front() == '"' && arg.back() == '"')
    arg = arg.substr(1, arg.size() - 2);

  std::optional<std::string> path = findInclude(arg);
  if (!path) fail(source, line, "The #include file \"" + arg + "\" not found.");
  if (source.includers.size() >= kMaxIncludeDepth)
    fail(source, line,
         "The #include file \"" + arg + "\" is nested more than " +
             std::to_string(kMaxIncludeDepth) + " deep (does it include itself?)");
  Source inner{*path, tag, source.includers};
  inner.includers.insert(inner.includers.begin(), source.name);
  processFile(*path, inner);
}

std::optional<std::string> MissionPreprocessor::findInclude(const std::string& name) const {
  if (name.empty()) return std::nullopt;
  std::vector<std::string> dirs{"."};
  dirs.insert(dirs.end(), options_.search_path.begin(), options_.search_path.end());
  // Every candidate is DIR/NAME relative to the working directory, even for an absolute
  // NAME, which is how the original behaves.
  for (const std::string& dir : dirs) {
    std::string candidate = dir + "/" + name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::string MissionPreprocessor::expandChecked(const std::string& raw, int line) {
  MacroTable::Expansion e = macros_.expand(raw);
  if (e.complete) return e.text;
  // Comment lines may mention macros freely.
  if (strBegins(stripBlankEnds(raw), "//")) return e.text;
  messages_.undefinedMacro(line, e.text);
  if (options_.strict) throw Abort{};
  if (options_.interactive || options_.impatient) {
    messages_.stream() << "Continue? [Y/n]" << std::flush;
    int key = options_.read_key ? options_.read_key() : -1;
    messages_.stream() << "\n";
    bool yes = key == 'y' || key == 'Y' || key == '\n' || key == '\r' || key == -1;
    bool no = key == 'n' || key == 'N' || key == 3;  // 3: Ctrl-C read as a key
    if (no || (options_.impatient && !yes)) throw Abort{};
  }
  // Without --lenient the line stays as written, so the gap is obvious in the output.
  return options_.lenient ? e.text : raw;
}

void MissionPreprocessor::emit(const std::string& raw, int line) {
  out_ += expandChecked(raw, line);
  out_ += '\n';
}
