#include "USimMarine.h"

#include <cmath>

#include "AngleUtils.h"
#include "MBUtils.h"
#include "MOOSTime.h"

namespace {
ParamTable::Handler doubleInto(double& target, double lo = -1e300, double hi = 1e300) {
  return [&target, lo, hi](const std::string& v, std::string& why) {
    double d = 0;
    if (!setDoubleOnString(d, v) || d < lo || d > hi) {
      why = "expected a number in [" + doubleToStringX(lo) + "," + doubleToStringX(hi) + "]";
      return false;
    }
    target = d;
    return true;
  };
}
}  // namespace

USimMarine::USimMarine(SimGeneration generation) {
  m_params.generation = generation;
  SetAppSynopsis(
      "uSimMarineV22 simulates one marine vehicle: it reads DESIRED_THRUST, DESIRED_RUDDER and "
      "DESIRED_ELEVATOR and posts the propagated position, heading, speed and depth.");
  declareParams();
  declareInterface();
}

void USimMarine::declareParams() {
  ParamTable& t = Params();
  t.add("start_x", m_start.x, "initial x (m)");
  t.add("start_y", m_start.y, "initial y (m)");
  t.add("start_heading", m_start.heading, "initial heading (deg)");
  t.add("start_speed", m_start.speed, "initial speed (m/s)");
  t.add("start_depth", m_start.depth, "initial depth (m)");
  t.add("start_pos", "x=..,y=..,speed=..,heading=..,depth=..", "all 0",
        "the five start values in one line", [this](const std::string& v, std::string& why) {
          auto s = parseVehiclePose(v, m_start);
          if (!s) {
            why = "expected x=, y=, speed=, heading=, depth=";
            return false;
          }
          m_start = *s;
          return true;
        });
  t.add("prefix", "string", "USM_", "prefix of the posted variables (an _ is appended if missing)",
        [this](const std::string& v, std::string& why) {
          std::string p = toupper(stripBlankEnds(v));
          if (p.empty() || strContainsWhite(p)) {
            why = "expected a variable prefix";
            return false;
          }
          if (p.back() != '_') p += "_";
          m_prefix = p;
          return true;
        });
  t.add("turn_rate", "double [0,100]", "70", "turn rate scale: 0 never turns",
        doubleInto(m_params.turn_rate, 0, 100));
  t.add("turn_loss", "double [0,1]", "0.85", "fraction of speed lost at full rudder",
        doubleInto(m_params.turn_loss, 0, 1));
  t.add("turn_spd_loss", "double [0,1]", "0.85", "same as turn_loss",
        doubleInto(m_params.turn_loss, 0, 1));
  t.add("max_acceleration", "double >= 0", "0", "m/s^2, 0 = unlimited",
        doubleInto(m_params.max_acceleration, 0));
  t.add("max_deceleration", "double >= 0", "0.5", "m/s^2, 0 = unlimited",
        doubleInto(m_params.max_deceleration, 0));
  t.add("max_depth_rate", "double >= 0", "0.5", "m/s at full elevator and speed",
        doubleInto(m_params.max_depth_rate, 0));
  t.add("max_depth_rate_speed", "double >= 0", "2.0",
        "speed at which the max depth rate is reached",
        doubleInto(m_params.max_depth_rate_speed, 0));
  t.add("buoyancy_rate", "double", "0.025", "m/s towards the surface",
        doubleInto(m_params.buoyancy_rate));
  t.add("rotate_speed", "double", "0", "external rotation (deg/s)",
        doubleInto(m_params.rotate_speed));
  // The drift forms are repeatable so that, as the guide says, the last one in the block wins.
  t.add(
      "drift_x", "double", "0", "external drift east (m/s)",
      [this](const std::string& v, std::string& why) {
        double d = 0;
        if (!setDoubleOnString(d, v)) return why = "expected a number", false;
        m_drift.setX(d);
        return true;
      },
      true);
  t.add(
      "drift_y", "double", "0", "external drift north (m/s)",
      [this](const std::string& v, std::string& why) {
        double d = 0;
        if (!setDoubleOnString(d, v)) return why = "expected a number", false;
        m_drift.setY(d);
        return true;
      },
      true);
  t.add(
      "drift_vector", "heading, magnitude", "0,0", "external drift as a vector",
      [this](const std::string& v, std::string& why) {
        if (!m_drift.setVectorFromString(v)) return why = "expected heading, magnitude", false;
        return true;
      },
      true);
  // The original still takes its older names of the drift parameters, with a warning.
  declareOldName("force_x", "drift_x");
  declareOldName("force_y", "drift_y");
  declareOldName("force_vector", "drift_vector");
  declareOldName("force_theta", "rotate_speed");
  t.add("thrust_map", "t:s, t:s, ...", "100:5", "thrust to speed map (see guide 54.8)",
        [this](const std::string& v, std::string& why) {
          ThrustMap probe;
          if (!probe.setFromString(v)) return why = "expected thrust:speed pairs", false;
          m_thrust_map_spec = v;
          return true;
        });
  t.add("thrust_reflect", "bool", "false", "negative thrust mirrors the positive map",
        [this](const std::string& v, std::string& why) {
          if (!setBooleanOnString(m_thrust_reflect, v)) return why = "expected true/false", false;
          return true;
        });
  t.add("thrust_factor", "double > 0", "20",
        "without a thrust_map, speed = thrust / thrust_factor (the default map 100:5)",
        doubleInto(m_thrust_factor, 1e-9));
  t.add("default_water_depth", "double >= 0", "0", "water depth for USM_ALTITUDE (0 = unknown)",
        doubleInto(m_water_depth, 0));
  t.add("sim_pause", "bool", "false", "start paused",
        [this](const std::string& v, std::string& why) {
          if (!setBooleanOnString(m_paused, v)) return why = "expected true/false", false;
          return true;
        });
  t.add("dual_state", "bool", "false",
        "also post the state as ground truth, <prefix>GT_X... (for pNodeReporter alt_nav)",
        [this](const std::string& v, std::string& why) {
          if (!setBooleanOnString(m_dual_state, v)) return why = "expected true/false", false;
          return true;
        });
  // The current-field file format is not documented, so the field cannot be simulated;
  // the parameters are known so that missions naming them load, with one clear warning.
  t.add("current_field", m_current_field,
        "current field file (not supported: format undocumented)");
  t.add("current_field_active", "bool", "false", "use the current field (not supported)",
        [](const std::string& v, std::string& why) {
          bool b = false;
          if (!setBooleanOnString(b, v)) return why = "expected true/false", false;
          return true;
        });
  t.add(
      "wormhole", "tag=T, madrid_poly={..} | weber_poly={..} | connection=from_madrid", "",
      "declare or extend a wormhole",
      [this](const std::string& v, std::string& why) {
        std::string tag;
        std::vector<std::pair<std::string, std::string>> parts;
        for (const std::string& raw : parseStringQ(v, ',')) {
          std::string rest = stripBlankEnds(raw);
          if (rest.empty()) continue;
          const std::string p = tolower(biteStringX(rest, '='));
          if (p == "tag")
            tag = rest;
          else
            parts.emplace_back(p, rest);
        }
        if (tag.empty()) return why = "a wormhole line needs tag=", false;
        Wormhole& w = wormholeFor(tag);
        for (const auto& [p, val] : parts)
          if (!w.setParam(p, val, why)) return false;
        return true;
      },
      true);
}

void USimMarine::declareOldName(const std::string& old_name, const std::string& name) {
  const ParamSpec* found = Params().find(name);
  if (!found) return;
  const ParamSpec spec = *found;  // adding to the table may move its entries
  Params().add(
      old_name, spec.type_text, spec.default_text, "deprecated: the old name of " + name,
      [this, apply = spec.apply, old_name, name](const std::string& v, std::string& why) {
        if (!apply(v, why)) return false;
        m_old_names_used.push_back(old_name + " is deprecated: use " + name);
        return true;
      },
      spec.repeatable);
}

void USimMarine::declareInterface() {
  Interface()
      .subscribes("DESIRED_THRUST", "thrust [-100,100]")
      .subscribes("DESIRED_RUDDER", "rudder [-100,100]")
      .subscribes("DESIRED_ELEVATOR", "elevator [-100,100]")
      .subscribes("USM_SIM_PAUSED", "true/false pauses/resumes the simulation")
      .subscribes("USM_RESET", "x=, y=, speed=, heading=, depth= resets the vehicle")
      .subscribes("USM_BUOYANCY_RATE, BUOYANCY_RATE", "float rate (m/s)")
      .subscribes("ROTATE_SPEED", "external rotation (deg/s)")
      .subscribes("DRIFT_X, DRIFT_Y", "external drift components (m/s)")
      .subscribes("DRIFT_VECTOR", "heading, magnitude replaces the drift")
      .subscribes("DRIFT_VECTOR_ADD, USM_DRIFT_VECTOR_ADD", "heading, magnitude added to the drift")
      .subscribes("DRIFT_VECTOR_MULT, USM_DRIFT_VECTOR_MULT", "factor applied to the drift")
      .subscribes("WATER_DEPTH, USM_WATER_DEPTH", "water depth for the altitude")
      .publishes("<prefix>X, <prefix>Y", "local position (m)")
      .publishes("<prefix>LAT, <prefix>LONG", "position (with LatOrigin/LongOrigin)")
      .publishes("<prefix>HEADING, <prefix>SPEED, <prefix>DEPTH", "heading (deg), speed, depth")
      .publishes("<prefix>Z, <prefix>PITCH", "-depth; pitch (rad, nose up positive)")
      .publishes("<prefix>YAW", "heading as math-frame radians")
      .publishes("<prefix>HEADING_OVER_GROUND, <prefix>SPEED_OVER_GROUND", "with drift")
      .publishes("<prefix>ALTITUDE", "water depth - depth, when the water depth is known")
      .publishes("USM_DRIFT_SUMMARY", "ang=, mag=, xmag=, ymag= when the drift changes")
      .publishes("<prefix>RESET_COUNT", "number of USM_RESETs");
}

Wormhole& USimMarine::wormholeFor(const std::string& tag) {
  for (Wormhole& w : m_wormholes)
    if (w.tag() == tag) return w;
  m_wormholes.emplace_back(tag);
  return m_wormholes.back();
}

bool USimMarine::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  ThrustMap map;
  if (!m_thrust_map_spec.empty()) {
    unsigned int pruned = 0;
    map.setFromString(m_thrust_map_spec, &pruned);
    if (pruned > 0)
      reportConfigWarning("thrust_map: " + uintToString(pruned) + " invalid pair(s) ignored");
  } else {
    map.clear();
    map.addPair(100, 100 / m_thrust_factor);
  }
  map.setReflect(m_thrust_reflect);
  m_model.setThrustMap(map);
  m_params.drift_x = m_drift.x();
  m_params.drift_y = m_drift.y();
  m_model.setParams(m_params);
  m_model.setState(m_start);
  for (const std::string& note : m_old_names_used) reportConfigWarning(note);
  if (!m_current_field.empty())
    reportConfigWarning("current_field " + m_current_field +
                        " ignored: current fields are not supported");
  for (const Wormhole& w : m_wormholes)
    if (!w.ready()) reportConfigWarning("wormhole " + w.tag() + " lacks madrid_poly or weber_poly");

  double lat = 0;
  double lon = 0;
  if (m_MissionReader.GetValue("LatOrigin", lat) && m_MissionReader.GetValue("LongOrigin", lon))
    m_geo_ok = m_geodesy.Initialise(lat, lon);
  if (!m_geo_ok) reportConfigWarning("No valid LatOrigin/LongOrigin: no LAT/LONG posted");
  registerVariables();
  return true;
}

bool USimMarine::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void USimMarine::registerVariables() {
  for (const char* v :
       {"DESIRED_THRUST", "DESIRED_RUDDER", "DESIRED_ELEVATOR", "USM_SIM_PAUSED", "USM_RESET",
        "USM_BUOYANCY_RATE", "BUOYANCY_RATE", "ROTATE_SPEED", "DRIFT_X", "DRIFT_Y", "DRIFT_VECTOR",
        "DRIFT_VECTOR_ADD", "USM_DRIFT_VECTOR_ADD", "DRIFT_VECTOR_MULT", "USM_DRIFT_VECTOR_MULT",
        "WATER_DEPTH", "USM_WATER_DEPTH"})
    Register(v, 0);
}

bool USimMarine::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) handleMail(msg);
  return true;
}

void USimMarine::handleMail(const CMOOSMsg& msg) {
  const std::string key = msg.GetKey();
  const double d = msg.IsDouble() ? msg.GetDouble() : std::atof(msg.GetString().c_str());
  const bool numeric = msg.IsDouble() || isNumber(msg.GetString());
  auto bad = [&]() { reportRunWarning("Bad value for " + key + ": " + msg.GetAsString()); };

  if (key == "DESIRED_THRUST" || key == "DESIRED_RUDDER" || key == "DESIRED_ELEVATOR") {
    if (!numeric || !std::isfinite(d)) return bad();
    const double v = std::clamp(d, -100.0, 100.0);
    if (key == "DESIRED_THRUST")
      m_act.thrust = v;
    else if (key == "DESIRED_RUDDER")
      m_act.rudder = v;
    else
      m_act.elevator = v;
  } else if (key == "USM_SIM_PAUSED") {
    bool p = false;
    if (!setBooleanOnString(p, msg.GetString())) return bad();
    m_paused = p;
  } else if (key == "USM_RESET") {
    auto s = parseVehiclePose(msg.GetString(), m_model.state());
    if (!s) return bad();
    m_model.setState(*s);
    ++m_reset_count;
    Notify(m_prefix + "RESET_COUNT", static_cast<double>(m_reset_count));
  } else if (key == "USM_BUOYANCY_RATE" || key == "BUOYANCY_RATE") {
    if (!numeric) return bad();
    m_model.params().buoyancy_rate = d;
  } else if (key == "ROTATE_SPEED") {
    if (!numeric) return bad();
    m_model.params().rotate_speed = d;
  } else if (key == "DRIFT_X" || key == "DRIFT_Y") {
    if (!numeric) return bad();
    (key == "DRIFT_X") ? m_drift.setX(d) : m_drift.setY(d);
  } else if (key == "DRIFT_VECTOR") {
    if (!m_drift.setVectorFromString(msg.GetAsString())) return bad();
  } else if (key == "DRIFT_VECTOR_ADD" || key == "USM_DRIFT_VECTOR_ADD") {
    if (!m_drift.addVectorFromString(msg.GetAsString())) return bad();
  } else if (key == "DRIFT_VECTOR_MULT" || key == "USM_DRIFT_VECTOR_MULT") {
    if (!numeric) return bad();
    m_drift.multiply(d);
  } else if (key == "WATER_DEPTH" || key == "USM_WATER_DEPTH") {
    if (!numeric || d < 0) return bad();
    m_water_depth = d;
  }
  m_model.params().drift_x = m_drift.x();
  m_model.params().drift_y = m_drift.y();
}

bool USimMarine::Iterate() {
  AppCastingMOOSApp::Iterate();
  const double now = MOOSTime();
  // Paused time is not simulated: resuming continues from the paused state.
  if (m_last_update >= 0 && !m_paused) {
    m_model.propagate(now - m_last_update, m_act);
    VehicleState s = m_model.state();
    for (Wormhole& w : m_wormholes)
      if (w.apply(s.x, s.y)) {
        ++m_wormhole_trips;
        m_model.setState(s);
      }
  }
  m_last_update = now;
  postState();
  AppCastingMOOSApp::PostReport();
  return true;
}

void USimMarine::postState() {
  postState(m_prefix);
  // The simulated navigation is perfect, so ground truth and the solution coincide.
  if (m_dual_state) postState(m_prefix + "GT_");
  const std::string drift = m_drift.summary();
  if (drift != m_last_drift_summary) {
    // Whatever the prefix, as the original (its logs: USM_DRIFT_SUMMARY with prefix NAV).
    Notify("USM_DRIFT_SUMMARY", drift);
    m_last_drift_summary = drift;
  }
}

void USimMarine::postState(const std::string& prefix) {
  const VehicleState& s = m_model.state();
  Notify(prefix + "X", s.x);
  Notify(prefix + "Y", s.y);
  Notify(prefix + "HEADING", s.heading);
  // The original posts the speed to the centimetre per second.
  Notify(prefix + "SPEED", std::round(s.speed * 100) / 100);
  Notify(prefix + "DEPTH", s.depth);
  Notify(prefix + "Z", -s.depth);
  Notify(prefix + "PITCH", s.pitch);
  Notify(prefix + "YAW", headingToRadians(s.heading));
  Notify(prefix + "HEADING_OVER_GROUND", m_model.headingOverGround());
  Notify(prefix + "SPEED_OVER_GROUND", m_model.speedOverGround());
  if (m_geo_ok) {
    double lat = 0;
    double lon = 0;
    if (m_geodesy.UTM2LatLong(s.x, s.y, lat, lon)) {
      Notify(prefix + "LAT", lat);
      Notify(prefix + "LONG", lon);
    }
  }
  if (m_water_depth > 0) Notify(prefix + "ALTITUDE", m_water_depth - s.depth);
}

bool USimMarine::buildReport() {
  const VehicleState& s = m_model.state();
  m_msgs << "Prefix: " << m_prefix << (m_paused ? "   (PAUSED)" : "") << "\n";
  m_msgs << "Pos (X,Y): " << doubleToString(s.x, 2) << ", " << doubleToString(s.y, 2) << "\n";
  m_msgs << "Heading:   " << doubleToString(s.heading, 2) << "\n";
  m_msgs << "Speed:     " << doubleToString(s.speed, 2) << "\n";
  m_msgs << "Depth:     " << doubleToString(s.depth, 2) << "\n";
  m_msgs << "Thrust/Rudder/Elevator: " << doubleToStringX(m_act.thrust, 1) << " / "
         << doubleToStringX(m_act.rudder, 1) << " / " << doubleToStringX(m_act.elevator, 1) << "\n";
  m_msgs << "Drift:     " << m_drift.summary() << "\n";
  m_msgs << "Thrust map: " << m_model.thrustMap().getMapString() << "\n";
  m_msgs << "Resets: " << m_reset_count << "   Wormhole trips: " << m_wormhole_trips << "\n";
  return true;
}
