// pContactMgrV20 (users guide ch. 49), and pBasicContactMgr, its older name: the contact
// manager of src/contacts/ContactManager behind a MOOS app. Contact reports (NODE_REPORT),
// ownship's navigation, alert requests (BCM_ALERT_REQUEST), custom report requests
// (BCM_REPORT_REQUEST), BCM_DISPLAY_RADII and the disable/enable variables go to the
// manager; each iteration posts what it returns. The appcast follows Listing 49.66.
#pragma once

#include <memory>
#include <string>

#include "AppCastingMOOSApp.h"
#include "ContactManager.h"
#include "MOOSGeodesy.h"

class PContactMgr : public AppCastingMOOSApp {
 public:
  // `program`: "pContactMgrV20" or "pBasicContactMgr" (only the help text differs).
  explicit PContactMgr(const std::string& program = "pContactMgrV20");

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  void registerVariables();

  std::unique_ptr<ContactManager> m_mgr;
  ContactManagerSettings m_settings;  // filled by the parameter table, then handed over
  std::vector<std::string> m_alert_lines;
  double m_default_alert_range = -1;
  double m_default_cpa_range = -1;
  CMOOSGeodesy m_geodesy;
};
