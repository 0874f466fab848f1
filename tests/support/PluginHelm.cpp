#include "PluginHelm.h"

#include <cstdlib>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"

PluginHelm::PluginHelm(const std::string& bhv, const IvPDomain& domain,
                       const std::string& ownship) {
  // Libraries of behaviors that are not built for this test may be stale or missing; a
  // behavior the test needs and lacks shows up as a configuration problem.
  LibraryLoadReport report;
  const char* dirs = std::getenv("IVP_BEHAVIOR_DIRS");
  if (dirs) loadBehaviorDirectory(dirs, m_registry, report);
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

std::string lastPost(const HelmIterationResult& result, const std::string& var) {
  std::string value;
  for (const auto& post : result.posts)
    if (post.var == var) value = post.valueText();
  return value;
}
