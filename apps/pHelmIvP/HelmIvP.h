// pHelmIvP: the IvP Helm as a MOOS app (guide ch. 5). A thin shell around HelmEngine:
// configuration, MOOS mail in, posts out, the start-up banner and the appcast.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "BehaviorRegistry.h"
#include "HelmEngine.h"

class HelmIvP : public AppCastingMOOSApp {
 public:
  HelmIvP();
  // Behavior files named on the command line, used together with `behaviors =` lines.
  void addBehaviorFile(const std::string& path);

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  void declareInterface();
  void registerHelmVariables();
  void publish(const VarDataPair& post);
  void printIteration(const HelmIterationResult& result);

  // Parameters (guide Listing 5.1).
  std::vector<std::string> m_bhv_files;
  std::vector<std::string> m_behavior_dirs;
  HelmOptions m_options;
  double m_ok_skew = 60;  // seconds; negative = any skew accepted
  std::string m_verbose = "terse";

  BehaviorRegistry m_registry;  // outlives m_engine: its libraries hold behavior code
  std::unique_ptr<HelmEngine> m_engine;
  std::vector<std::string> m_registered;
};
