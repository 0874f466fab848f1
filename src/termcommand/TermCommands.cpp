#include "TermCommands.h"

#include <algorithm>

#include "MBUtils.h"
#include "TextTable.h"

namespace {

// "cue --> var --> value": the value keeps any further "-->".
bool splitSpec(const std::string& spec, std::string& cue, std::string& var, std::string& value) {
  const size_t a = spec.find("-->");
  if (a == std::string::npos) return false;
  const size_t b = spec.find("-->", a + 3);
  if (b == std::string::npos) return false;
  cue = stripBlankEnds(spec.substr(0, a));
  var = stripBlankEnds(spec.substr(a + 3, b - a - 3));
  value = stripBlankEnds(spec.substr(b + 3));
  return !cue.empty() && !var.empty() && var.find_first_of(" \t") == std::string::npos;
}

std::string shownValue(const TermCommands::Command& c) {
  const PokeValue v = c.poke.valueAt(0);
  if (v.is_double) return c.value;
  return "\"" + v.sval + "\"";
}

}  // namespace

bool TermCommands::add(const std::string& spec, std::string& why) {
  std::string cue, var, value;
  if (!splitSpec(spec, cue, var, value)) {
    why = "expected cmd = <cue> --> <variable> --> <value>";
    return false;
  }
  auto poke = PokeRequest::parse(var + "=" + value);
  if (!poke) {
    why = "cannot post '" + value + "' to " + var;
    return false;
  }
  Command c{cue, var, value, *poke};
  auto same = std::find_if(commands_.begin(), commands_.end(),
                           [&](const Command& x) { return x.cue == cue; });
  if (same != commands_.end())
    *same = std::move(c);
  else
    commands_.push_back(std::move(c));
  return true;
}

std::vector<const TermCommands::Command*> TermCommands::matches() const {
  std::vector<const Command*> out;
  for (const Command& c : commands_)
    if (c.cue.compare(0, input_.size(), input_) == 0) out.push_back(&c);
  return out;
}

const TermCommands::Command* TermCommands::selected() const {
  for (const Command& c : commands_)
    if (c.cue == input_) return &c;
  return nullptr;
}

void TermCommands::complete() {
  const auto m = matches();
  if (m.empty()) return;
  std::string common = m.front()->cue;
  for (const Command* c : m) {
    size_t n = 0;
    while (n < common.size() && n < c->cue.size() && common[n] == c->cue[n]) ++n;
    common.resize(n);
  }
  if (common.size() > input_.size()) input_ = common;
}

void TermCommands::key(char c, std::vector<Command>& posts) {
  if (!escape_.empty() || c == '\033') {
    escape_ += c;
    if (escape_.size() < 3) return;
    if (escape_ == "\033[A" && history_at_ > 0) input_ = history_[--history_at_];
    if (escape_ == "\033[B" && history_at_ < history_.size()) {
      ++history_at_;
      input_ = history_at_ < history_.size() ? history_[history_at_] : "";
    }
    escape_.clear();  // other sequences (left, right...) do nothing
    return;
  }
  if (c == '\r' || c == '\n') {
    if (const Command* s = selected()) {
      posts.push_back(*s);
      history_.push_back(s->cue);
    }
    input_.clear();
    history_at_ = history_.size();
  } else if (c == '\t') {
    complete();
  } else if (c == 0x7f || c == '\b') {
    if (!input_.empty()) input_.pop_back();
  } else if (c == 0x15) {  // Ctrl-U: clear the line
    input_.clear();
  } else if (static_cast<unsigned char>(c) >= 0x20) {
    input_ += c;
  }
}

std::vector<TermCommands::Command> TermCommands::type(const std::string& keys) {
  std::vector<Command> posts;
  for (char c : keys) key(c, posts);
  return posts;
}

std::string TermCommands::screen() const {
  TextTable t({"Cue", "VarName", "VarValue"});
  const Command* sel = selected();
  if (sel) {
    t.addRow({sel->cue, sel->var, shownValue(*sel) + " <-- SELECT"});
  } else {
    for (const Command* c : matches()) t.addRow({c->cue, c->var, shownValue(*c)});
  }
  return t.render("  ") + "\n> " + input_;
}
