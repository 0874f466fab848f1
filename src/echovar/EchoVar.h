// pEchoVar's engine (users guide ch. 57), free of MOOS: configured with echo and flip
// mappings and logic conditions, fed incoming mail, and asked once per iteration for the
// posts to make.
//
// Each iteration: the conditions are evaluated on the latest values (mail of this
// iteration included). If they hold, the mail held so far and then this iteration's mail
// are mapped in the order received; if not, the mail is held (hold_messages, the default)
// or dropped. With echo_latest_only an echo posts only the last of its values per
// iteration. A cycle among the echoes stops everything.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "FlipMapping.h"
#include "HeldMail.h"
#include "LogicCondition.h"
#include "LogicVariables.h"

struct EchoMapping {
  std::string source;
  std::string dest;
  unsigned hits = 0;   // mail received on the source
  unsigned posts = 0;  // values posted on the destination
};

struct FlipState {
  FlipMapping flip;
  unsigned hits = 0;
  unsigned posts = 0;
};

class EchoVar {
 public:
  // `echo = SRC -> DEST`; false with `why` on a bad line.
  bool addEcho(const std::string& line, std::string& why);
  // `flip:<key> = <component> = <value>`.
  bool addFlipLine(const std::string& key, const std::string& line, std::string& why);
  bool addCondition(const std::string& text, std::string& why);
  void setHoldMessages(bool v) { m_hold = v; }
  void setEchoLatestOnly(bool v) { m_latest_only = v; }

  // Checks the whole configuration once it is read: the echo cycle (which disables the
  // engine) and incomplete flips (which are dropped). Returns one line per problem.
  std::vector<std::string> finishConfig();
  bool disabled() const { return m_cycle.has_value(); }
  // "NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y" when disabled.
  std::string cycleText() const;

  // Every variable to subscribe to: echo and flip sources, then the conditions' variables.
  std::vector<std::string> subscriptions() const;

  void onMail(const EchoMail& mail);
  std::vector<EchoMail> iterate();

  bool conditionsMet() const;
  bool holdMessages() const { return m_hold; }
  bool echoLatestOnly() const { return m_latest_only; }
  size_t heldCount() const { return m_held.size(); }
  const std::vector<EchoMapping>& echoes() const { return m_echoes; }
  const std::vector<FlipState>& flips() const { return m_flips; }

 private:
  bool isSource(const std::string& var) const;
  void map(const EchoMail& mail, std::vector<EchoMail>& posts,
           std::vector<std::optional<EchoMail>>& latest);

  std::vector<EchoMapping> m_echoes;
  std::vector<FlipState> m_flips;  // in the order their keys first appear
  std::vector<LogicCondition> m_conditions;
  bool m_hold = true;
  bool m_latest_only = false;
  std::optional<std::vector<std::string>> m_cycle;

  LogicValueMap m_values;           // latest values of the condition variables
  std::vector<EchoMail> m_pending;  // this iteration's mail on mapped sources
  HeldMail m_held;
};
