#include "ProcessTable.h"

#include <algorithm>

#include "MBUtils.h"

namespace {
// '1' first, as in the guide's figures, then letters and the other digits.
constexpr const char kIds[] = "1abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ23456789";
}  // namespace

ProcessTable::Process* ProcessTable::find(const std::string& name) {
  for (Process& p : procs_)
    if (p.name == name) return &p;
  return nullptr;
}

char ProcessTable::nextId() const {
  for (const char* c = kIds; *c; ++c)
    if (!byId(*c)) return *c;
  return '?';  // beyond 61 processes the rest cannot be selected by key
}

void ProcessTable::onClients(const std::string& clients, double time) {
  for (const std::string& raw : parseString(clients, ',')) {
    std::string name = stripBlankEnds(raw);
    if (name.empty()) continue;
    Process* p = find(name);
    if (!p) {
      procs_.push_back({nextId(), name, time, -1, Mark::None});
      continue;
    }
    p->listed_time = time;
  }
}

void ProcessTable::onMail(const std::string& source, double time) {
  if (Process* p = find(source)) p->mail_time = time;
}

const ProcessTable::Process* ProcessTable::byId(char id) const {
  if (id == '?') return nullptr;
  for (const Process& p : procs_)
    if (p.id == id) return &p;
  return nullptr;
}

void ProcessTable::setMark(const std::string& name, Mark mark) {
  if (Process* p = find(name)) p->mark = mark;
}

bool ProcessTable::isExcluded(const std::string& name) const {
  return std::any_of(procs_.begin(), procs_.end(),
                     [&](const Process& p) { return p.name == name && p.mark == Mark::Excluded; });
}

std::vector<std::string> ProcessTable::included() const {
  std::vector<std::string> out;
  for (const Process& p : procs_)
    if (p.mark == Mark::Included) out.push_back(p.name);
  return out;
}

void ProcessTable::clearMarks() {
  for (Process& p : procs_) p.mark = Mark::None;
}
