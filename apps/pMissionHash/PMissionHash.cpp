#include "PMissionHash.h"

#include "MBUtils.h"
#include "MOOSRandomSeed.h"
#include "MOOSTime.h"
#include "WebOption.h"

namespace {
const char* const kViewerWarning =
    "pMarineViewer is running too: both post a mission hash and they will conflict";
}

PMissionHash::PMissionHash() {
  SetConfigBlockOptional();  // the guide: running without a block is normal, no warning
  SetAppSynopsis(
      "The pMissionHash app is used for generating a MISSION_HASH posting. Normally this is "
      "produced by pMarineViewer. In headless missions not running pMarineViewer, this app can "
      "be used instead. They should not both be run.");
  Params()
      .add("mission_hash_var", m_hash_var, "variable the mission hash is posted to")
      .add("mhash_short_var", m_short_var,
           "variable for the short hash (e.g. LUSH-ARMY); not posted when empty");
  Interface()
      .subscribes("DB_CLIENTS", "warns while pMarineViewer is connected")
      .subscribes("RESET_MHASH", "makes and posts a new hash")
      .publishes("MISSION_HASH",
                 "mhash=250127-1826S-LUSH-ARMY,utc=1738020397.43 (mission_hash_var)")
      .publishes("<mhash_short_var>", "LUSH-ARMY, when configured");
}

void PMissionHash::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of pMissionHash:\n";
  printWebOptionHelp(out);
}

bool PMissionHash::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_rng.seed(MOOSRandomSeed(GetAppName()));
  m_hash_var = stripBlankEnds(m_hash_var);
  m_short_var = stripBlankEnds(m_short_var);
  if (m_hash_var.empty()) {
    reportConfigWarning("mission_hash_var may not be empty; MISSION_HASH is used");
    m_hash_var = "MISSION_HASH";
  }
  if (m_short_var == m_hash_var) {
    reportConfigWarning("mhash_short_var may not be mission_hash_var; the short hash is off");
    m_short_var.clear();
  }
  m_hash = MissionHash::generate(MOOSPacingTime(), m_rng);
  registerVariables();
  return true;
}

bool PMissionHash::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  m_last_post = -1;  // a DB that restarted has lost it
  return true;
}

void PMissionHash::registerVariables() {
  Register("DB_CLIENTS", 0);
  Register("RESET_MHASH", 0);
}

bool PMissionHash::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() == "RESET_MHASH") {
      m_hash = MissionHash::generate(MOOSPacingTime(), m_rng);
      m_last_post = -1;
      reportEvent("Mission hash reset: " + m_hash.hash);
    } else if (msg.GetKey() == "DB_CLIENTS") {
      const bool was_present = m_viewer_present;
      m_viewer_present = false;
      for (const std::string& client : parseString(msg.GetString(), ','))
        if (strBegins(stripBlankEnds(client), "pMarineViewer")) m_viewer_present = true;
      if (m_viewer_present && !was_present) reportRunWarning(kViewerWarning);
      if (!m_viewer_present && was_present) retractRunWarning(kViewerWarning);
    }
  }
  return true;
}

void PMissionHash::postHash() {
  Notify(m_hash_var, m_hash.posting());
  if (!m_short_var.empty()) Notify(m_short_var, m_hash.shortForm());
  m_last_post = MOOSTime();
}

bool PMissionHash::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (IsConnected() && (m_last_post < 0 || MOOSTime() - m_last_post >= kRepostInterval)) postHash();
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PMissionHash::buildReport() {
  m_msgs << m_hash_var << "=" << m_hash.posting() << "\n";
  if (!m_short_var.empty()) m_msgs << m_short_var << "=" << m_hash.shortForm() << "\n";
  return true;
}
