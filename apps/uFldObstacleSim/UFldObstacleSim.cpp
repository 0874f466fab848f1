#include "UFldObstacleSim.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"

UFldObstacleSim::UFldObstacleSim() {
  SetAppSynopsis(
      "uFldObstacleSim reads ground-truth obstacles from an obstacle file (gen_obstacles) and "
      "posts them to the fleet: as polygons (GIVEN_OBSTACLE, KNOWN_OBSTACLE, VIEW_POLYGON) or "
      "as simulated sensor points on each vehicle's TRACKED_FEATURE_<VNAME>. It re-posts them "
      "every refresh_interval and when a vehicle appears, and can regenerate the field once "
      "every vehicle is clear of the region.");
  ObstacleSimSettings& s = m_settings;
  PolygonStyle& p = s.poly_style;
  ParamTable& t = Params();
  t.add("obstacle_file", s.obstacle_file, "the obstacle file (see gen_obstacles)");
  t.add("poly_vert_color", p.vertex_color, "color of the obstacles' vertices");
  t.add("poly_edge_color", p.edge_color, "color of the obstacles' edges");
  t.add("poly_fill_color", p.fill_color, "fill color of the obstacles");
  t.add("poly_label_color", p.label_color, "color of the obstacles' labels");
  t.add("poly_vert_size", p.vertex_size, 0, 1e9, "vertex size of the obstacles");
  t.add("poly_edge_size", p.edge_size, 0, 1e9, "edge size of the obstacles");
  t.add("poly_transparency", p.fill_transparency, 0, 1e9, "fill transparency of the obstacles");
  t.add("draw_region", s.draw_region, "draw the obstacle region");
  t.add("region_edge_color", s.region_edge_color, "edge color of the region");
  for (const char* name : {"region_vert_color", "region_fill_color"})
    t.add(name, s.region_vertex_color, "vertex color of the region");
  t.add("post_points", s.post_points, "simulated sensor points instead of GIVEN_OBSTACLE");
  t.add("rate_points", "int", "5", "points per obstacle in sensor range, per iteration",
        [&s](const std::string& v, std::string& why) {
          if (!setUIntOnString(s.rate_points, v)) return why = "expected an integer >= 0", false;
          return true;
        });
  t.add("point_size", s.point_size, 0, 1e9, "size of the drawn sensor points");
  t.add("min_duration", s.min_duration, "shortest random obstacle duration (-1: none)");
  t.add("max_duration", s.max_duration, "longest random obstacle duration");
  t.add("refresh_interval", s.refresh_interval, "seconds between re-posts (-1: never)");
  t.add("reset_interval", s.reset_interval, "seconds between field resets (-1: never)");
  t.add("reset_range", s.reset_range, 0, 1e9,
        "m every vehicle must be clear of the region to reset");
  t.add("reuse_ids", s.reuse_ids, "false: a reset field gets new labels");
  t.add("sensor_range", s.sensor_range, 0, 1e9, "range (m) at which sensor points are generated");
  t.add("post_visuals", s.post_visuals, "VIEW_POLYGON and VIEW_POINT posts");
  t.add("drift_vector", "heading,speed", "0,0",
        "ours: every obstacle drifts (degrees, m/s) and is re-posted each drift_repost m",
        [&s](const std::string& v, std::string& why) {
          std::string rest = v;
          const std::string heading = biteStringX(rest, ',');
          if (!setDoubleOnString(s.drift_heading, heading) ||
              !setNonNegDoubleOnString(s.drift_speed, stripBlankEnds(rest)))
            return why = "expected heading,speed", false;
          return true;
        });
  t.add("drift_repost", s.drift_repost, 0.01, 1e9, "m a drifting obstacle moves between posts");
  t.add("app_logging", "true|false|file", "false", "accepted; this app keeps no log of its own",
        [](const std::string&, std::string&) { return true; });
  Interface()
      .subscribes("NODE_REPORT", "vehicles' positions and colors; a new one gets a re-post")
      .subscribes("VEHICLE_CONNECT, OBM_CONNECT", "re-post everything")
      .subscribes("UFOS_RESET", "reset the field once every vehicle is clear")
      .subscribes("UFOS_POINT_SIZE", "bigger, smaller or a size for the drawn points")
      .subscribes("UFOS_DRIFT", "heading,speed: the obstacles' drift (ours)")
      .publishes("KNOWN_OBSTACLE", "pts={..},label=..,duration=.. (ground truth, shoreside)")
      .publishes("GIVEN_OBSTACLE", "the same, for the vehicles (not in points mode)")
      .publishes("TRACKED_FEATURE_<VNAME>", "x=..,y=..,key=<label> (points mode)")
      .publishes("VIEW_POLYGON, VIEW_POINT", "the obstacles, the region, the sensor points")
      .publishes("UFOS_MIN_RNG", "the file's min_range, at start-up")
      .publishes("PLOGGER_CMD", "COPY_FILE_REQUEST = <obstacle_file>, at start-up");
}

bool UFldObstacleSim::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  ObstacleField field;
  if (m_settings.obstacle_file.empty()) {
    reportConfigWarning("No obstacle_file given: no obstacles");
  } else {
    std::ifstream in(m_settings.obstacle_file);
    if (!in) {
      reportConfigWarning("Cannot read obstacle_file " + m_settings.obstacle_file);
    } else {
      std::stringstream text;
      text << in.rdbuf();
      ObstacleFileResult r = parseObstacleFile(text.str());
      for (const std::string& e : r.errors)
        reportConfigWarning(m_settings.obstacle_file + ": " + e);
      field = std::move(r.field);
    }
  }
  m_sim = std::make_unique<ObstacleSimulator>(m_settings, std::move(field), std::random_device{}());
  registerVariables();
  return true;
}

bool UFldObstacleSim::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldObstacleSim::registerVariables() {
  for (const char* v : {"NODE_REPORT", "VEHICLE_CONNECT", "OBM_CONNECT", "UFOS_RESET",
                        "UFOS_POINT_SIZE", "UFOS_DRIFT"})
    Register(v, 0);
}

bool UFldObstacleSim::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "NODE_REPORT") {
      if (!m_sim->handleNodeReport(msg.GetString()))
        reportRunWarning("Unreadable NODE_REPORT: " + msg.GetString());
    } else if (key == "VEHICLE_CONNECT" || key == "OBM_CONNECT") {
      m_sim->requestRepost();
    } else if (key == "UFOS_RESET") {
      m_sim->requestReset();
      reportEvent("Reset requested: " + msg.GetAsString());
    } else if (key == "UFOS_DRIFT") {
      if (!m_sim->handleDrift(msg.GetAsString()))
        reportRunWarning("Bad UFOS_DRIFT: " + msg.GetAsString());
    } else if (key == "UFOS_POINT_SIZE") {
      if (!m_sim->handlePointSize(msg.GetAsString()))
        reportRunWarning("Bad UFOS_POINT_SIZE: " + msg.GetAsString());
    }
  }
  return true;
}

bool UFldObstacleSim::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (!m_startup_posted) {
    notifyPostings(*this, m_sim->startupPostings());
    m_startup_posted = true;
  }
  const unsigned int resets = m_sim->resetTotal();
  notifyPostings(*this, m_sim->iterate(MOOSTime()));
  if (m_sim->resetTotal() != resets) reportEvent("Obstacle field reset");
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldObstacleSim::buildReport() {
  const ObstacleSimulator& sim = *m_sim;
  const ObstacleSimSettings& s = sim.settings();
  const ObstacleField& f = sim.field();
  m_msgs << "================================\n";
  m_msgs << "Config (Obstacles) \n";
  m_msgs << "  Obstacles: " << sim.obstacles().size() << "\n";
  m_msgs << "  MinRange:  " << doubleToStringX(f.min_range) << "\n";
  m_msgs << "  MinSize:   " << doubleToStringX(f.min_size) << "\n";
  m_msgs << "  MaxSize:   " << doubleToStringX(f.max_size) << "\n";
  m_msgs << "  ReuseIDs:  " << boolToString(s.reuse_ids) << "\n";
  m_msgs << "Config (Points)  \n";
  m_msgs << "  Post Points:   " << boolToString(s.post_points) << "\n";
  m_msgs << "  Rate Points:   " << s.rate_points << "\n";
  m_msgs << "Config (Duration)\n";
  m_msgs << "  Min Duration:  " << doubleToString(s.min_duration, 1) << "\n";
  m_msgs << "  Max Duration:  " << doubleToString(s.max_duration, 1) << "\n";
  m_msgs << "  Refresh Intrv: " << doubleToStringX(s.refresh_interval) << "\n";
  m_msgs << "Config (Reset)   \n";
  m_msgs << "  Reset Range:   " << doubleToStringX(s.reset_range) << "\n";
  m_msgs << "  Reset_Interv:  " << doubleToStringX(s.reset_interval) << "\n";
  m_msgs << "================================\n";
  m_msgs << "State (Obstacles)               \n";
  m_msgs << "  Obstacles Posted: " << sim.obstaclesPosted() << "\n";
  m_msgs << "State (resetting)   \n";
  m_msgs << "  Min Poly Range: " << doubleToStringX(sim.minRegionRange(), 1) << "\n";
  m_msgs << "  Reset Pending:  " << boolToString(sim.resetPending()) << "\n";
  m_msgs << "  Newly Exited :  " << boolToString(sim.newlyExited()) << "\n";
  m_msgs << "  Reset Tstamp :  " << doubleToString(sim.resetTime(), 0) << "\n";
  m_msgs << "  Reset Total  :  " << sim.resetTotal() << "\n\n\n";
  // The original's table: each column as wide as its widest cell, dashes the full width.
  std::vector<std::vector<std::string>> rows = {{"Obs", "Obs", "Points", "Given"},
                                                {"Key", "Duration", "Published", "Published"}};
  for (const ObstacleSimulator::Obstacle& o : sim.obstacles())
    rows.push_back({o.spec.label(), doubleToString(o.spec.duration, 1),
                    uintToString(o.points_posted), uintToString(o.given_posted)});
  std::vector<size_t> width(4, 0);
  for (const auto& r : rows)
    for (size_t c = 0; c < 4; ++c) width[c] = std::max(width[c], r[c].size());
  rows.insert(rows.begin() + 2, std::vector<std::string>());
  for (size_t c = 0; c < 4; ++c) rows[2].push_back(std::string(width[c], '-'));
  for (const auto& r : rows) {
    std::string line;
    for (size_t c = 0; c < 4; ++c)
      line += c + 1 < 4 ? r[c] + std::string(width[c] - r[c].size() + 2, ' ') : r[c];
    m_msgs << line << "\n";
  }
  return true;
}
