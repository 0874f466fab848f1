// pMissionEval (guide ch. 67): waits for the lead conditions of each aspect of its logic
// sequence, grades the mission pass or fail from the pass and fail conditions, and then,
// once: posts the pass or fail flags and the result flags, MISSION_RESULT and
// MISSION_EVALUATED, and appends a line of report columns to the report file. Flags and
// columns may hold $[MACRO]s: the built-ins (GRADE, MHASH_*, DATE...) or any MOOS variable.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "LogicSequence.h"
#include "LogicVariables.h"
#include "MissionFlag.h"
#include "MissionHash.h"
#include "ResultReport.h"

class PMissionEval : public AppCastingMOOSApp {
 public:
  PMissionEval();

  void PrintHelp(std::ostream& out) const override;

  MissionGrade grade() const { return m_sequence.grade(); }
  const LogicSequence& sequence() const { return m_sequence; }
  const std::string& latestLine() const { return m_latest_line; }
  // The value of a macro as flags and columns see it; nullopt when it has none yet.
  std::optional<std::string> macro(const std::string& name) const;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  void registerVariables();
  std::vector<std::string> variablesRead() const;
  void update();
  void finish();
  // Posts each flag with its macros expanded; adds the variables to `posted`.
  void postFlags(const std::vector<MissionFlag>& flags, std::set<std::string>& posted);
  std::string expand(const std::string& text) const;

  LogicSequence m_sequence;
  std::vector<MissionFlag> m_pass_flags, m_fail_flags, m_result_flags;
  std::vector<std::string> m_report_columns;
  std::string m_report_file;
  ReportLineFormat m_line_format = ReportLineFormat::White;
  std::string m_mission_form;
  std::string m_mission_mod;

  LogicValueMap m_values;  // the latest value of every variable received
  std::optional<MissionHash> m_mhash;
  std::optional<double> m_db_uptime;
  std::string m_latest_line;
  std::string m_posted_check_status;
};
