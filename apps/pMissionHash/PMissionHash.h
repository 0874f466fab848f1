// pMissionHash (guide ch. 65): makes a random mission hash at start-up and posts it (and,
// if configured, its short form) on connecting and every 30 s of MOOS time after, so late
// joiners and every log get it. RESET_MHASH makes a new one; a pMarineViewer in DB_CLIENTS
// is a run warning, since both would post conflicting hashes.
#pragma once

#include <random>
#include <string>

#include "AppCastingMOOSApp.h"
#include "MissionHash.h"

class PMissionHash : public AppCastingMOOSApp {
 public:
  static constexpr double kRepostInterval = 30;  // MOOS seconds

  PMissionHash();

  void PrintHelp(std::ostream& out) const override;

  const MissionHash& hash() const { return m_hash; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void postHash();

  std::string m_hash_var = "MISSION_HASH";
  std::string m_short_var;  // empty: the short form is not posted

  std::mt19937 m_rng;
  MissionHash m_hash;
  double m_last_post = -1;  // MOOS time; < 0: due now
  bool m_viewer_present = false;
};
