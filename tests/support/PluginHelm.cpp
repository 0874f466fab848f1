#include "PluginHelm.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "XYFormatUtils.h"

IvPDomain courseSpeedDomain(unsigned int speed_points, bool optional_depth) {
  IvPDomain domain;
  domain.addDomain("course", 0, 359, 360);
  domain.addDomain("speed", 0, 4, speed_points);
  if (optional_depth) domain.addDomain("depth", 0, 500, 501, true);
  return domain;
}

PluginHelm::PluginHelm(const std::string& bhv, const IvPDomain& domain,
                       const std::string& ownship) {
  const char* dirs = std::getenv("IVP_BEHAVIOR_DIRS");
  if (!dirs) throw std::runtime_error("IVP_BEHAVIOR_DIRS is not set");
  LibraryLoadReport report;
  loadBehaviorDirectory(dirs, m_registry, report);
  m_load_errors = report.errors;
  HelmOptions options;
  options.domain = domain;
  options.start_in_drive = true;
  options.ownship = ownship;
  m_engine = std::make_unique<HelmEngine>(options, m_registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(bhv, "test.bhv");
  m_engine->configure(file);
}

void PluginHelm::mail(const std::string& var, double value) {
  m_engine->setCurrTime(m_now);
  m_engine->handleMail(var, value);
}

void PluginHelm::mail(const std::string& var, const std::string& value) {
  m_engine->setCurrTime(m_now);
  m_engine->handleMail(var, value);
}

HelmIterationResult PluginHelm::step(double dt) {
  m_now += dt;
  return m_engine->iterate(m_now);
}

HelmIterationResult PluginHelm::stepAt(double x, double y, double dt) {
  m_now += dt;
  mail("NAV_X", x);
  mail("NAV_Y", y);
  return m_engine->iterate(m_now);
}

std::string lastPost(const HelmIterationResult& result, const std::string& var,
                     const std::string& contains) {
  std::string value;
  for (const auto& post : result.posts)
    if (post.var == var && post.valueText().find(contains) != std::string::npos)
      value = post.valueText();
  return value;
}

std::vector<std::string> postsOf(const HelmIterationResult& result, const std::string& var) {
  std::vector<std::string> out;
  for (const auto& post : result.posts)
    if (post.var == var) out.push_back(post.valueText());
  return out;
}

std::string fixtureMissionFile(const std::string& rel) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  const std::string path = std::string(shared ? shared : "../shared") + "/fixtures/missions/" + rel;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool isRingAround(const std::string& spec, double x, double y, double radius) {
  const XYPolygon ring = string_to_poly(spec);
  if (ring.size() < 3) return false;
  for (unsigned int i = 0; i < ring.size(); ++i)
    if (std::fabs(std::hypot(ring.get_vx(i) - x, ring.get_vy(i) - y) - radius) > 0.5) return false;
  return true;
}
