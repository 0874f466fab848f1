#include "ULoadWatch.h"

#include "MBUtils.h"
#include "ReportTable.h"

ULoadWatch::ULoadWatch() {
  SetAppSynopsis(
      "uLoadWatch follows the <APP>_ITER_GAP and <APP>_ITER_LEN every appcasting app posts, "
      "and warns (LOAD_WARNING, a run warning) when an app's gap exceeds its threshold.");
  Params()
      .add("breach_trigger", "int >= 0", "1", "offenses forgiven per app before a breach",
           [this](const std::string& v, std::string& why) {
             if (setIntOnString(m_breach_trigger, v) && m_breach_trigger >= 0) return true;
             return why = "expected an integer >= 0", false;
           })
      .add("near_breach_thresh", "double (0,1)", "off",
           "near breach above 1 + f * (thresh - 1), f the fraction given",
           [this](const std::string& v, std::string& why) {
             double f = 0;
             if (!setDoubleOnString(f, v) || f <= 0 || f >= 1)
               return why = "expected a number between 0 and 1", false;
             m_watch.setNearBreachThresh(f);
             return true;
           })
      .add(
          "thresh", "app=NAME|any, gapthresh=N", "none", "the gap above which NAME breaches",
          [this](const std::string& v, std::string& why) { return m_watch.addThresh(v, why); },
          true);
  Interface()
      .subscribes("*_ITER_GAP", "each app's gap between iterations / its scheduled interval")
      .subscribes("*_ITER_LEN", "each app's iteration length / its scheduled interval")
      .publishes("LOAD_WARNING", "\"PHELMIVP ITER_GAP 3.2 over thresh 1.5\" on a breach")
      .publishes("ULW_BREACH", "true, on each breach")
      .publishes("ULW_BREACH_COUNT", "breaches so far, all apps")
      .publishes("ULW_BREACH_LIST", "apps with a breach")
      .publishes("ULW_NEAR_BREACH", "true, on each near breach")
      .publishes("ULW_NEAR_BREACH_COUNT", "near breaches so far, all apps")
      .publishes("ULW_NEAR_BREACH_LIST", "apps with a near breach");
}

bool ULoadWatch::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_watch.setBreachTrigger(static_cast<unsigned>(m_breach_trigger));
  if (m_watch.thresholds().empty())
    reportConfigWarning("no thresh configured: gaps are shown but never breach");
  registerVariables();
  return true;
}

bool ULoadWatch::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void ULoadWatch::registerVariables() {
  Register("*_ITER_GAP", "*", 0);
  Register("*_ITER_LEN", "*", 0);
}

bool ULoadWatch::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (!msg.IsDouble()) continue;
    const std::string& key = msg.GetKey();
    if (strEnds(key, "_ITER_GAP") && key.size() > 9) {
      if (auto event = m_watch.onGap(key.substr(0, key.size() - 9), msg.GetDouble()))
        handle(*event);
    } else if (strEnds(key, "_ITER_LEN") && key.size() > 9) {
      m_watch.onLen(key.substr(0, key.size() - 9), msg.GetDouble());
    }
  }
  return true;
}

void ULoadWatch::handle(const LoadEvent& e) {
  if (e.near) {
    Notify("ULW_NEAR_BREACH", "true");
    Notify("ULW_NEAR_BREACH_COUNT", double(m_watch.nearBreachCount()));
    Notify("ULW_NEAR_BREACH_LIST", m_watch.nearBreachList());
    reportEvent("Near breach: " + e.text());
  } else {
    Notify("LOAD_WARNING", e.text());
    Notify("ULW_BREACH", "true");
    Notify("ULW_BREACH_COUNT", double(m_watch.breachCount()));
    Notify("ULW_BREACH_LIST", m_watch.breachList());
    reportRunWarning(e.text());
  }
}

bool ULoadWatch::Iterate() {
  AppCastingMOOSApp::Iterate();
  // The counts start at 0, as the original's logs show them.
  if (!m_counts_posted && IsConnected()) {
    Notify("ULW_BREACH_COUNT", double(m_watch.breachCount()));
    Notify("ULW_NEAR_BREACH_COUNT", double(m_watch.nearBreachCount()));
    m_counts_posted = true;
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool ULoadWatch::buildReport() {
  m_msgs << "Configured Thresholds:\n";
  // ANY first, then the named apps (Listing 51.75).
  if (auto any = m_watch.thresholds().find("ANY"); any != m_watch.thresholds().end())
    m_msgs << "ANY: " << doubleToStringX(any->second, 4) << "\n";
  for (const auto& [app, thresh] : m_watch.thresholds())
    if (app != "ANY") m_msgs << app << ": " << doubleToStringX(thresh, 4) << "\n";
  m_msgs << "Breach trigger: " << m_watch.breachTrigger() << "   Near breach thresh: "
         << (m_watch.nearBreachThresh() ? doubleToStringX(*m_watch.nearBreachThresh(), 4) : "off")
         << "\n"
         << "Breaches: " << m_watch.breachCount()
         << "   Near breaches: " << m_watch.nearBreachCount() << "\n\n";
  ReportTable table({{"Application", "AvgGap", "MaxGap", "AvgLen", "MaxLen"}});
  for (const auto& [app, s] : m_watch.stats())
    table.addRow({app, doubleToString(s.avgGap(), 2), doubleToString(s.gap_max, 2),
                  doubleToString(s.avgLen(), 2), doubleToString(s.len_max, 2)});
  m_msgs << table.text();
  return true;
}
