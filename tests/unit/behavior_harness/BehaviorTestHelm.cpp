#include "BehaviorTestHelm.h"

#include <cstdlib>
#include <stdexcept>

#include "BehaviorFileReader.h"

BehaviorTestHelm::BehaviorTestHelm(const std::string& bhv_text, Options options) {
  const char* dirs = std::getenv("IVP_BEHAVIOR_DIRS");
  if (!dirs) throw std::runtime_error("IVP_BEHAVIOR_DIRS is not set");
  LibraryLoadReport report;
  loadBehaviorDirectory(dirs, m_registry, report);
  m_load_errors = report.errors;
  HelmOptions o;
  o.domain.addDomain("course", 0, 359, 360);
  o.domain.addDomain("speed", 0, 4, options.speed_points);
  if (options.depth) o.domain.addDomain("depth", 0, 500, 501, true);
  o.start_in_drive = true;
  o.ownship = options.ownship;
  m_engine = std::make_unique<HelmEngine>(o, m_registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(bhv_text, "test.bhv");
  m_engine->configure(file);
}

void BehaviorTestHelm::mail(const std::string& var, const std::string& value) {
  m_engine->setCurrTime(m_now);
  m_engine->handleMail(var, value);
}

void BehaviorTestHelm::mail(const std::string& var, double value) {
  m_engine->setCurrTime(m_now);
  m_engine->handleMail(var, value);
}

HelmIterationResult BehaviorTestHelm::step(double dt) {
  m_now += dt;
  return m_engine->iterate(m_now);
}

HelmIterationResult BehaviorTestHelm::stepAt(double x, double y, double dt) {
  m_now += dt;
  mail("NAV_X", x);
  mail("NAV_Y", y);
  return m_engine->iterate(m_now);
}

std::string BehaviorTestHelm::lastPost(const HelmIterationResult& r, const std::string& var,
                                       const std::string& contains) {
  std::string last;
  for (const auto& p : r.posts)
    if (p.var == var && p.valueText().find(contains) != std::string::npos) last = p.valueText();
  return last;
}
