// The behavior types the helm can build, whether loaded from libraries or registered
// in-process (tests, statically linked behaviors).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "IvPBehavior.h"

// A new behavior, or why there is none. `library` keeps the plugin that holds the
// behavior's code loaded; it must outlive `behavior`, hence the member order.
struct CreatedBehavior {
  std::shared_ptr<const void> library;
  std::unique_ptr<IvPBehavior> behavior;
  std::string error;
};

class BehaviorRegistry {
 public:
  using Factory = std::function<IvPBehavior*(std::string, IvPDomain)>;

  // The first registration of a type wins, as the first directory on a search path does.
  // False when the type is already known.
  bool add(const std::string& type, Factory factory, std::shared_ptr<const void> library = {},
           std::string origin = "static");
  bool knows(const std::string& type) const { return m_entries.count(type) > 0; }
  // "static" or the library file the type came from.
  std::string origin(const std::string& type) const;
  std::vector<std::string> types() const;

  // Never throws: a factory that throws or returns null gives an error.
  CreatedBehavior create(const std::string& type, const IvPDomain& domain) const;

 private:
  struct Entry {
    Factory factory;
    std::shared_ptr<const void> library;
    std::string origin;
  };
  std::map<std::string, Entry> m_entries;
};
