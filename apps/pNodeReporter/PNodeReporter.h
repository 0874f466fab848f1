// pNodeReporter (users guide ch. 52): posts NODE_REPORT_LOCAL each iteration from the NAV_*
// variables, the platform configuration and the helm's state, plus the optional
// PLATFORM_REPORT_LOCAL and the PNR_MHASH odometry.
#pragma once

#include <string>

#include "AppCastingMOOSApp.h"
#include "MissionHashOdometer.h"
#include "NodeReporter.h"
#include "PlatformReport.h"

class PNodeReporter : public AppCastingMOOSApp {
 public:
  PNodeReporter();

  const NodeReporter& reporter() const { return m_reporter; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  void declareInterface();
  void registerVariables();

  NodeReporter m_reporter;
  // The alternate navigation solution (guide 52.2.7), reported under its own name.
  NodeReporter m_alt_reporter;
  std::string m_alt_prefix;        // e.g. NAV_GT_ ("" = off)
  std::string m_alt_name = "_GT";  // leading '_': appended to the vehicle name
  std::string m_alt_group;         // "" = the main report's group
  PlatformReport m_platform_report;
  MissionHashOdometer m_odometer;
  std::string m_node_report_var = "NODE_REPORT_LOCAL";
  std::string m_plat_report_var = "PLATFORM_REPORT_LOCAL";
  bool m_json_only = false;  // json_report = true
  std::string m_json_var;    // json_report = <VAR>: a second, JSON report
  bool m_paused = false;
  double m_nav_grace_period = 10;  // s after start-up before missing nav is a warning
  std::string m_last_report;
  unsigned long m_posted = 0;
};
