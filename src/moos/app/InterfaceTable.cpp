#include "InterfaceTable.h"

#include <algorithm>
#include <sstream>

InterfaceTable& InterfaceTable::publishes(const std::string& var, const std::string& doc) {
  pubs_.push_back({var, doc});
  return *this;
}

InterfaceTable& InterfaceTable::subscribes(const std::string& var, const std::string& doc) {
  subs_.push_back({var, doc});
  return *this;
}

namespace {

void section(std::ostringstream& out, const char* title,
             const std::vector<InterfaceTable::Entry>& entries) {
  out << title << "\n" << std::string(std::string(title).size(), '-') << "\n";
  if (entries.empty()) out << "  (none)\n";
  size_t width = 0;
  for (const auto& e : entries) width = std::max(width, e.name.size());
  for (const auto& e : entries)
    out << "  " << e.name << std::string(width - e.name.size() + 2, ' ') << e.doc << "\n";
  out << "\n";
}

}  // namespace

std::string InterfaceTable::text(const std::string& app_name) const {
  std::ostringstream out;
  std::string title = app_name + " INTERFACE";
  out << std::string(title.size() + 10, '=') << "\n"
      << title << "\n"
      << std::string(title.size() + 10, '=') << "\n\n";
  section(out, "SUBSCRIPTIONS:", subs_);
  section(out, "PUBLICATIONS:", pubs_);
  return out.str();
}
