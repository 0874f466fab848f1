#include "BehaviorRegistry.h"

#include <exception>

bool BehaviorRegistry::add(const std::string& type, Factory factory,
                           std::shared_ptr<const void> library, std::string origin) {
  if (type.empty() || !factory || knows(type)) return false;
  m_entries[type] = Entry{std::move(factory), std::move(library), std::move(origin)};
  return true;
}

std::string BehaviorRegistry::origin(const std::string& type) const {
  auto it = m_entries.find(type);
  return it == m_entries.end() ? std::string() : it->second.origin;
}

std::vector<std::string> BehaviorRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, entry] : m_entries) out.push_back(type);
  return out;
}

CreatedBehavior BehaviorRegistry::create(const std::string& type, const IvPDomain& domain) const {
  CreatedBehavior out;
  auto it = m_entries.find(type);
  if (it == m_entries.end()) {
    out.error = "unknown behavior type: " + type;
    return out;
  }
  out.library = it->second.library;
  try {
    out.behavior.reset(it->second.factory(type, domain));
  } catch (const std::exception& e) {
    out.error = "creating " + type + " threw: " + e.what();
  } catch (...) {
    out.error = "creating " + type + " threw an unknown exception";
  }
  if (!out.behavior && out.error.empty()) out.error = "the factory for " + type + " returned null";
  if (out.behavior) out.behavior->setBehaviorType(type);
  return out;
}
