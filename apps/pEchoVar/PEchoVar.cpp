#include "PEchoVar.h"

#include "MBUtils.h"
#include "ReportTable.h"

namespace {
void banner(std::ostream& out, const std::string& title) {
  const std::string bar(55, '=');
  out << bar << "\n" << title << "\n" << bar << "\n\n";
}
}  // namespace

PEchoVar::PEchoVar() {
  SetAppSynopsis(
      "pEchoVar re-publishes variables under another name (echo), or picks and renames the "
      "fields of a string of field=value pairs (flip), optionally only while logic "
      "conditions hold.");
  Params()
      .add(
          "echo", "SOURCE -> DEST", "none", "post each value of SOURCE also on DEST",
          [this](const std::string& v, std::string& why) { return m_engine.addEcho(v, why); }, true)
      .add("echo_latest_only", m_latest_only,
           "post only the latest value of each echo per iteration")
      .add(
          "condition", "logic condition", "none",
          "all conditions must hold or echo and flip posts are held",
          [this](const std::string& v, std::string& why) { return m_engine.addCondition(v, why); },
          true)
      .addKeyed("flip",
                "source_variable|dest_variable|source_separator|dest_separator|"
                "filter|component = value",
                "one part of the flip named <key>",
                [this](const std::string& key, const std::string& v, std::string& why) {
                  return m_engine.addFlipLine(key, v, why);
                })
      .add("hold_messages", m_hold,
           "while conditions fail, keep the latest mail per variable for when they hold");
  Interface()
      .subscribes("<echo and flip sources>", "the variables mapped")
      .subscribes("<condition variables>", "what the conditions read")
      .publishes("<echo and flip destinations>", "the mapped values");
}

bool PEchoVar::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_engine.setHoldMessages(m_hold);
  m_engine.setEchoLatestOnly(m_latest_only);
  for (const std::string& problem : m_engine.finishConfig()) {
    reportConfigWarning(problem);
    if (m_engine.disabled() && problem.rfind("echo cycle", 0) == 0) reportRunWarning(problem);
  }
  registerVariables();
  return true;
}

bool PEchoVar::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PEchoVar::registerVariables() {
  if (m_engine.disabled()) return;
  for (const std::string& var : m_engine.subscriptions()) Register(var, 0);
}

bool PEchoVar::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (msg.IsDouble())
      m_engine.onMail({msg.GetKey(), msg.GetDouble()});
    else if (msg.IsString())
      m_engine.onMail({msg.GetKey(), msg.GetString()});
  }
  return true;
}

bool PEchoVar::Iterate() {
  AppCastingMOOSApp::Iterate();
  for (const EchoMail& post : m_engine.iterate()) {
    if (post.value.isNumber())
      Notify(post.var, post.value.number());
    else
      Notify(post.var, post.value.string());
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PEchoVar::buildReport() {
  m_msgs << "conditions_met:  " << boolToString(m_engine.conditionsMet()) << "\n"
         << "hold_messages:  " << boolToString(m_engine.holdMessages()) << "\n"
         << "echo_latest_only: " << boolToString(m_engine.echoLatestOnly()) << "\n";
  if (m_engine.heldCount() > 0) m_msgs << "held_messages:  " << m_engine.heldCount() << "\n";
  m_msgs << "\n";
  banner(m_msgs, "Echoes: (" + std::to_string(m_engine.echoes().size()) + ")");
  ReportTable echoes({{"Source", "", "Dest", "Hits", "Posts"}});
  for (const EchoMapping& e : m_engine.echoes())
    echoes.addRow({e.source, "-->", e.dest, std::to_string(e.hits), std::to_string(e.posts)});
  m_msgs << echoes.text() << "\n";
  banner(m_msgs, "Flips: (" + std::to_string(m_engine.flips().size()) + ")");
  ReportTable flips({{"Key", "Hits", "Source", "Dest", "Src", "Dest", "", "Old", "New"},
                     {"", "", "", "", "Sep", "Sep", "Filter", "Field", "Field"}});
  for (const FlipState& f : m_engine.flips())
    for (const auto& [from, to] : f.flip.components)
      flips.addRow({f.flip.key, std::to_string(f.hits), f.flip.source_var, f.flip.dest_var,
                    f.flip.source_separator, f.flip.dest_separator, f.flip.filterText(), from, to});
  m_msgs << flips.text();
  return true;
}
