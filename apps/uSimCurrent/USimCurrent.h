// uSimCurrent (users guide ch. 63): reads a current field file and, every iteration once the
// vehicle's NAV_X and NAV_Y are known, posts the current there as DRIFT_VECTOR
// ("heading, magnitude"), which uSimMarineV22 applies as its external drift.
#pragma once

#include <optional>
#include <string>

#include "AppCastingMOOSApp.h"
#include "CurrentField.h"

class USimCurrent : public AppCastingMOOSApp {
 public:
  USimCurrent();

  bool fieldLoaded() const { return m_field_loaded; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void loadField();
  void postFieldViews();

  std::string m_field_file;
  bool m_active = true;

  CurrentField m_field;
  bool m_field_loaded = false;
  std::string m_field_path;  // where the file was found
  std::optional<double> m_nav_x;
  std::optional<double> m_nav_y;
  std::string m_last_drift;  // the last DRIFT_VECTOR value posted
  unsigned int m_drift_posts = 0;
};
