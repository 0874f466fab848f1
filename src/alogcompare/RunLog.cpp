#include "RunLog.h"

#include <algorithm>
#include <tuple>

#include "AlogReader.h"

bool RunLog::read(const std::string& path, const NamePatternList& keep, std::string& error) {
  m_path = path;
  m_posts.clear();
  m_variables.clear();
  m_bad_lines = 0;
  AlogReader reader;
  if (!reader.open(path)) {
    error = reader.error();
    return false;
  }
  AlogEntry entry;
  std::string last_var;  // logs list one variable many times in a row: skip the set lookup
  while (reader.nextEntry(entry)) {
    if (entry.var != last_var) {
      last_var = std::string(entry.var);
      m_variables.insert(last_var);
    }
    if (!keep.matchesName(entry.var)) continue;
    m_posts.push_back({entry.timestamp, last_var, std::string(sourceApp(entry.src)),
                       std::string(trimmedValue(entry))});
  }
  if (reader.readFailed()) {
    error = reader.error();
    return false;
  }
  // A run stopped by a signal may end in a cut line; the rest is still worth comparing.
  m_bad_lines = reader.badLineCount();
  std::stable_sort(m_posts.begin(), m_posts.end(),
                   [](const LogPost& a, const LogPost& b) { return a.time < b.time; });
  // Repeats have the same stamp; after sorting they sit among the posts of that instant.
  std::vector<LogPost> unique;
  unique.reserve(m_posts.size());
  for (LogPost& p : m_posts) {
    bool repeat = false;
    for (auto it = unique.rbegin(); it != unique.rend() && it->time == p.time && !repeat; ++it)
      repeat = it->var == p.var && it->value == p.value;
    if (!repeat) unique.push_back(std::move(p));
  }
  m_posts = std::move(unique);
  return true;
}

std::optional<double> RunLog::firstPost(const std::string& var, const std::string& value,
                                        double from) const {
  for (const LogPost& p : m_posts)
    if (p.time >= from && p.var == var && p.value == value) return p.time;
  return std::nullopt;
}
