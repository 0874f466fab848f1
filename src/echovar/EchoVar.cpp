#include "EchoVar.h"

#include <algorithm>

#include "EchoCycle.h"
#include "MBUtils.h"

bool EchoVar::addEcho(const std::string& line, std::string& why) {
  const size_t arrow = line.find("->");
  const std::string from = arrow == std::string::npos ? "" : stripBlankEnds(line.substr(0, arrow));
  const std::string to = arrow == std::string::npos ? "" : stripBlankEnds(line.substr(arrow + 2));
  if (from.empty() || to.empty() || strContainsWhite(from) || strContainsWhite(to))
    return why = "expected echo = SOURCE_VAR -> DEST_VAR", false;
  m_echoes.push_back({from, to});
  return true;
}

bool EchoVar::addFlipLine(const std::string& key, const std::string& line, std::string& why) {
  if (key.empty()) return why = "expected flip:<key> = ...", false;
  auto it = std::find_if(m_flips.begin(), m_flips.end(),
                         [&](const FlipState& f) { return f.flip.key == key; });
  if (it == m_flips.end()) {
    m_flips.push_back({});
    m_flips.back().flip.key = key;
    it = m_flips.end() - 1;
  }
  return it->flip.configure(line, why);
}

bool EchoVar::addCondition(const std::string& text, std::string& why) {
  LogicParseResult parsed = LogicCondition::parse(text);
  if (!parsed.ok()) return why = "bad logic condition: " + parsed.error.describe(), false;
  m_conditions.push_back(*parsed.condition);
  return true;
}

std::vector<std::string> EchoVar::finishConfig() {
  std::vector<std::string> problems;
  std::vector<std::pair<std::string, std::string>> edges;
  for (const EchoMapping& e : m_echoes) edges.emplace_back(e.source, e.dest);
  m_cycle = findEchoCycle(edges);
  if (m_cycle) problems.push_back("echo cycle " + cycleText() + ": no echo or flip is posted");
  for (auto it = m_flips.begin(); it != m_flips.end();) {
    const std::string problem = it->flip.problem();
    if (problem.empty()) {
      ++it;
    } else {
      problems.push_back(problem + ": flip ignored");
      it = m_flips.erase(it);
    }
  }
  return problems;
}

std::string EchoVar::cycleText() const {
  std::string out;
  if (m_cycle)
    for (const std::string& v : *m_cycle) out += (out.empty() ? "" : " -> ") + v;
  return out;
}

std::vector<std::string> EchoVar::subscriptions() const {
  std::vector<std::string> vars;
  auto add = [&](const std::string& v) {
    if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
  };
  for (const EchoMapping& e : m_echoes) add(e.source);
  for (const FlipState& f : m_flips) add(f.flip.source_var);
  for (const LogicCondition& c : m_conditions)
    for (const std::string& v : c.getVarNames()) add(v);
  return vars;
}

bool EchoVar::isSource(const std::string& var) const {
  return std::any_of(m_echoes.begin(), m_echoes.end(),
                     [&](const EchoMapping& e) { return e.source == var; }) ||
         std::any_of(m_flips.begin(), m_flips.end(),
                     [&](const FlipState& f) { return f.flip.source_var == var; });
}

void EchoVar::onMail(const EchoMail& mail) {
  m_values.set(mail.var, mail.value);
  if (!isSource(mail.var)) return;
  for (EchoMapping& e : m_echoes)
    if (e.source == mail.var) ++e.hits;
  for (FlipState& f : m_flips)
    if (f.flip.source_var == mail.var) ++f.hits;
  m_pending.push_back(mail);
}

bool EchoVar::conditionsMet() const {
  return std::all_of(m_conditions.begin(), m_conditions.end(),
                     [this](const LogicCondition& c) { return c.evaluate(m_values); });
}

std::vector<EchoMail> EchoVar::iterate() {
  std::vector<EchoMail> mail;
  mail.swap(m_pending);
  std::vector<EchoMail> posts;
  if (disabled()) return posts;
  if (!conditionsMet()) {
    if (m_hold)
      for (EchoMail& m : mail) m_held.hold(std::move(m));
    return posts;
  }
  // Newer mail on a held variable supersedes the held message (the guide's grapes arriving
  // in the same batch as DEGREES=30 still leave pears unposted).
  std::vector<EchoMail> held = m_held.release();
  std::erase_if(held, [&](const EchoMail& h) {
    return std::any_of(mail.begin(), mail.end(), [&](const EchoMail& m) { return m.var == h.var; });
  });
  std::vector<std::optional<EchoMail>> latest(m_echoes.size());
  for (const EchoMail& m : held) map(m, posts, latest);
  for (const EchoMail& m : mail) map(m, posts, latest);
  for (size_t i = 0; i < latest.size(); ++i)
    if (latest[i]) {
      posts.push_back(*latest[i]);
      ++m_echoes[i].posts;
    }
  return posts;
}

void EchoVar::map(const EchoMail& mail, std::vector<EchoMail>& posts,
                  std::vector<std::optional<EchoMail>>& latest) {
  for (size_t i = 0; i < m_echoes.size(); ++i) {
    EchoMapping& e = m_echoes[i];
    if (e.source != mail.var) continue;
    if (m_latest_only) {
      latest[i] = EchoMail{e.dest, mail.value};
    } else {
      posts.push_back({e.dest, mail.value});
      ++e.posts;
    }
  }
  for (FlipState& f : m_flips) {
    if (f.flip.source_var != mail.var) continue;
    const std::string text =
        mail.value.isNumber() ? doubleToStringX(mail.value.number(), 6) : mail.value.string();
    if (auto out = f.flip.apply(text)) {
      posts.push_back({f.flip.dest_var, *out});
      ++f.posts;
    }
  }
}
