// pAutoPoke (guide ch. 66): posts its configured flags once, as soon as it is connected and
// the mission is ready for them: `required_nodes` vehicles counted by the shore broker
// (UFSB_NODE_COUNT) and, our addition, every app named in `required_apps` connected to the
// MOOSDB (seen in DB_RWSUMMARY), so a poke is not made before its reader is running.
#pragma once

#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "MissionFlag.h"

class PAutoPoke : public AppCastingMOOSApp {
 public:
  PAutoPoke();

  void PrintHelp(std::ostream& out) const override;

  bool flagsPosted() const { return m_posted; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  bool ready() const;
  bool appPresent(const std::string& app) const;
  void postFlags();

  std::vector<MissionFlag> m_flags;
  int m_required_nodes = 0;
  std::vector<std::string> m_required_apps;

  double m_node_count = 0;
  std::vector<std::string> m_apps_present;  // from the latest DB_RWSUMMARY
  bool m_posted = false;
};
