#include "PMarinePID.h"

#include <algorithm>

#include "MBUtils.h"
#include "MOOSTime.h"

PMarinePID::PMarinePID() {
  SetAppSynopsis(
      "pMarinePIDV22 converts the helm's desired heading, speed and depth into rudder, thrust "
      "and elevator commands with PID controllers.");
  declareParams();
  declareInterface();
}

void PMarinePID::declareParams() {
  ParamTable& t = Params();
  t.add("verbose", m_verbose, "more detail in the appcast");
  t.add("depth_control", m_cfg.depth_control, "also control depth (DESIRED_ELEVATOR)");
  struct Gain {
    const char* prefix;
    PIDGains* g;
    const char* what;
  };
  for (const Gain& g : {Gain{"yaw_pid_", &m_cfg.yaw, "heading (deg) -> rudder"},
                        Gain{"speed_pid_", &m_cfg.speed, "speed (m/s) -> thrust"},
                        Gain{"z_to_pitch_pid_", &m_cfg.z_to_pitch, "depth (m) -> pitch (deg)"},
                        Gain{"pitch_pid_", &m_cfg.pitch, "pitch (deg) -> elevator"}}) {
    const std::string p = g.prefix;
    const std::string w = g.what;
    t.add(p + "kp", g.g->kp, "proportional gain, " + w);
    t.add(p + "kd", g.g->kd, "derivative gain, " + w);
    t.add(p + "ki", g.g->ki, "integral gain, " + w);
    t.add(p + "integral_limit", g.g->integral_limit, "cap on the integral term, " + w);
  }
  t.add("maxrudder", m_cfg.max_rudder, 0, 100, "rudder limit");
  t.add("maxthrust", m_cfg.max_thrust, 0, 100, "thrust limit");
  t.add("maxpitch", m_cfg.max_pitch, 0, 90, "pitch limit (deg)");
  t.add("maxelevator", m_cfg.max_elevator, 0, 100, "elevator limit");
  t.add("speed_factor", m_cfg.speed_factor,
        "non-zero: DESIRED_THRUST = DESIRED_SPEED * speed_factor instead of the speed PID");
  t.add("tardy_helm_threshold", m_cfg.helm_stale_time, 0, 1e9,
        "MOOS s without DESIRED_* mail before commanding stops (0 = never)");
  t.add("tardy_nav_threshold", m_cfg.nav_stale_time, 0, 1e9,
        "MOOS s without NAV_* mail before commanding stops (0 = never)");
  t.add("sim_instability", m_sim_instability, "accepted for compatibility; has no effect");
}

void PMarinePID::declareInterface() {
  Interface()
      .subscribes("DESIRED_HEADING, DESIRED_SPEED, DESIRED_DEPTH", "the helm's decision")
      .subscribes("NAV_HEADING, NAV_SPEED, NAV_DEPTH, NAV_PITCH", "the vehicle's state")
      .subscribes("IVPHELM_STATE", "commanding only while DRIVE")
      .subscribes("MOOS_MANUAL_OVERRIDE, MOOS_MANUAL_OVERIDE", "true stops commanding")
      .publishes("DESIRED_RUDDER", "[-maxrudder, maxrudder]")
      .publishes("DESIRED_THRUST", "[-maxthrust, maxthrust]")
      .publishes("DESIRED_ELEVATOR", "[-maxelevator, maxelevator], with depth_control");
}

bool PMarinePID::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  // Under a high time warp a few real milliseconds of scheduling jitter are many MOOS
  // seconds; never call inputs stale before half a real second without them.
  const double floor = 0.5 * GetMOOSTimeWarp();
  MarinePIDConfig cfg = m_cfg;
  if (cfg.helm_stale_time > 0) cfg.helm_stale_time = std::max(cfg.helm_stale_time, floor);
  if (cfg.nav_stale_time > 0) cfg.nav_stale_time = std::max(cfg.nav_stale_time, floor);
  m_ctrl.setConfig(cfg);
  registerVariables();
  return true;
}

bool PMarinePID::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PMarinePID::registerVariables() {
  for (const char* v :
       {"DESIRED_HEADING", "DESIRED_SPEED", "DESIRED_DEPTH", "NAV_HEADING", "NAV_SPEED",
        "NAV_DEPTH", "NAV_PITCH", "IVPHELM_STATE", "MOOS_MANUAL_OVERRIDE", "MOOS_MANUAL_OVERIDE"})
    Register(v, 0);
}

bool PMarinePID::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  // Freshness is judged by arrival time on our own clock, so skew between the poster's
  // clock and ours cannot make inputs look stale.
  const double t = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string key = msg.GetKey();
    if (key == "IVPHELM_STATE") {
      m_helm_state = msg.GetString();
      m_helm_state_ok = strBegins(toupper(m_helm_state), "DRIVE");
      continue;
    }
    if (key == "MOOS_MANUAL_OVERRIDE" || key == "MOOS_MANUAL_OVERIDE") {
      bool v = false;
      if (setBooleanOnString(v, msg.GetAsString()))
        m_override = v;
      else
        reportRunWarning("Bad value for " + key + ": " + msg.GetAsString());
      continue;
    }
    if (!msg.IsDouble()) {
      reportRunWarning(key + " should be a number, got \"" + msg.GetString() + "\"");
      continue;
    }
    const double v = msg.GetDouble();
    if (key == "DESIRED_HEADING")
      m_ctrl.setDesiredHeading(v, t);
    else if (key == "DESIRED_SPEED")
      m_ctrl.setDesiredSpeed(v, t);
    else if (key == "DESIRED_DEPTH")
      m_ctrl.setDesiredDepth(v, t);
    else if (key == "NAV_HEADING")
      m_ctrl.setNavHeading(v, t);
    else if (key == "NAV_SPEED")
      m_ctrl.setNavSpeed(v, t);
    else if (key == "NAV_DEPTH")
      m_ctrl.setNavDepth(v, t);
    else if (key == "NAV_PITCH")
      m_ctrl.setNavPitch(v);
  }
  updateHelmDriving();
  return true;
}

void PMarinePID::updateHelmDriving() { m_ctrl.setHelmDriving(m_helm_state_ok && !m_override); }

bool PMarinePID::Iterate() {
  AppCastingMOOSApp::Iterate();
  const double now = MOOSTime();
  m_idle_reason = m_ctrl.idleReason(now);
  if (auto cmd = m_ctrl.step(now)) {
    Notify("DESIRED_RUDDER", cmd->rudder);
    Notify("DESIRED_THRUST", cmd->thrust);
    if (cmd->elevator) Notify("DESIRED_ELEVATOR", *cmd->elevator);
    m_last_cmd = *cmd;
    m_was_commanding = true;
    ++m_posts;
  } else if (m_was_commanding) {
    // Leave the actuators at rest rather than at the last command.
    Notify("DESIRED_RUDDER", 0.0);
    Notify("DESIRED_THRUST", 0.0);
    if (m_cfg.depth_control) Notify("DESIRED_ELEVATOR", 0.0);
    m_last_cmd = ActuatorCommand{};
    m_was_commanding = false;
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PMarinePID::buildReport() {
  m_msgs << "Helm state: " << m_helm_state << (m_override ? "  (manual override)" : "") << "\n";
  m_msgs << "Commanding: " << (m_idle_reason.empty() ? "yes" : "no (" + m_idle_reason + ")")
         << "\n";
  m_msgs << "Rudder: " << doubleToString(m_last_cmd.rudder, 2)
         << "  Thrust: " << doubleToString(m_last_cmd.thrust, 2);
  if (m_last_cmd.elevator) m_msgs << "  Elevator: " << doubleToString(*m_last_cmd.elevator, 2);
  m_msgs << "\n";
  if (m_verbose) {
    m_msgs << "Depth control: " << boolToString(m_cfg.depth_control)
           << "  speed_factor: " << doubleToStringX(m_cfg.speed_factor) << "\n";
    m_msgs << "Command posts: " << m_posts << "\n";
  }
  return true;
}
