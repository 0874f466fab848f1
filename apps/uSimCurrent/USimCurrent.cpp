#include "USimCurrent.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "MBUtils.h"

USimCurrent::USimCurrent() {
  SetAppSynopsis(
      "uSimCurrent reads a current field file and posts the current at the vehicle's "
      "position (NAV_X, NAV_Y) as DRIFT_VECTOR for uSimMarineV22.");
  Params()
      .add("current_field", m_field_file, "name of a file describing a current field")
      .add("current_field_active", m_active,
           "whether the current field is applied (drift posted); default true");
  Interface()
      .subscribes("NAV_X", "the vehicle's x position (local coordinates)")
      .subscribes("NAV_Y", "the vehicle's y position (local coordinates)")
      .publishes("DRIFT_VECTOR", "\"heading, magnitude\": the current at the vehicle")
      .publishes("USC_CFIELD_SUMMARY", "summary of the configured current field")
      .publishes("VIEW_VECTOR", "the field's samples, for GUI rendering");
}

bool USimCurrent::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  loadField();
  registerVariables();
  return true;
}

// The file is looked up as given (relative to the launch folder, as the original does) and
// then next to the mission file, so a mission launched from elsewhere still finds it.
void USimCurrent::loadField() {
  if (m_field_file.empty()) {
    reportConfigWarning("current_field not set: expected the name of a current field file");
    return;
  }
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates{fs::path(m_field_file)};
  const std::string mission = m_MissionReader.GetFileName();
  if (fs::path(m_field_file).is_relative() && !mission.empty())
    candidates.push_back(fs::path(mission).parent_path() / m_field_file);
  for (const fs::path& p : candidates) {
    std::ifstream in(p);
    if (!in) continue;
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> problems;
    m_field = CurrentField::fromText(text.str(), problems);
    for (const std::string& problem : problems)
      reportConfigWarning("current_field " + m_field_file + ", " + problem);
    if (m_field.samples().empty())
      reportConfigWarning("current_field " + m_field_file + " holds no current samples");
    m_field_loaded = true;
    m_field_path = p.string();
    return;
  }
  reportConfigWarning("current_field file not found: " + m_field_file +
                      " (expected a readable current field file)");
}

bool USimCurrent::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  if (m_field_loaded) {
    Notify("USC_CFIELD_SUMMARY", m_field.summary());
    postFieldViews();
  }
  return true;
}

void USimCurrent::registerVariables() {
  Register("NAV_X", 0);
  Register("NAV_Y", 0);
}

void USimCurrent::postFieldViews() {
  const std::vector<XYVector>& samples = m_field.samples();
  for (size_t i = 0; i < samples.size(); ++i) {
    XYVector view = samples[i];
    view.set_label("usc_" + std::to_string(i));
    Notify("VIEW_VECTOR", view.get_spec(3));
  }
}

bool USimCurrent::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key != "NAV_X" && key != "NAV_Y") continue;
    if (!msg.IsDouble()) {
      reportRunWarning(key + " is not a number: " + msg.GetString());
      continue;
    }
    (key == "NAV_X" ? m_nav_x : m_nav_y) = msg.GetDouble();
  }
  return true;
}

bool USimCurrent::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_active && m_field_loaded && m_nav_x && m_nav_y) {
    // Outside the field the current is zero, so the vehicle stops drifting on leaving it.
    const std::optional<XYVector> drift = m_field.driftAt(*m_nav_x, *m_nav_y);
    const double ang = drift ? drift->ang() : 0;
    const double mag = drift ? drift->mag() : 0;
    m_last_drift = doubleToStringX(ang, 2) + ", " + doubleToStringX(mag, 4);
    Notify("DRIFT_VECTOR", m_last_drift);
    ++m_drift_posts;
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool USimCurrent::buildReport() {
  m_msgs << "Current field file: " << (m_field_file.empty() ? "(none)" : m_field_file) << "\n";
  m_msgs << "Loaded from:        " << (m_field_loaded ? m_field_path : "(not loaded)") << "\n";
  m_msgs << "Field:              " << m_field.summary() << "\n";
  m_msgs << "Active:             " << boolToString(m_active) << "\n\n";
  m_msgs << "NAV_X, NAV_Y:       " << (m_nav_x ? doubleToStringX(*m_nav_x, 2) : std::string("?"))
         << ", " << (m_nav_y ? doubleToStringX(*m_nav_y, 2) : std::string("?")) << "\n";
  m_msgs << "DRIFT_VECTOR:       " << (m_last_drift.empty() ? "(not posted)" : m_last_drift) << " ("
         << m_drift_posts << " posts)\n";
  return true;
}
