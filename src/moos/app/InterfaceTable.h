// The variables an app publishes and subscribes to, declared once with a one-line doc each,
// for --interface and --help.
#pragma once

#include <string>
#include <vector>

class InterfaceTable {
 public:
  struct Entry {
    std::string name;
    std::string doc;
  };
  InterfaceTable& publishes(const std::string& var, const std::string& doc);
  InterfaceTable& subscribes(const std::string& var, const std::string& doc);

  const std::vector<Entry>& publications() const { return pubs_; }
  const std::vector<Entry>& subscriptions() const { return subs_; }

  // The --interface text: a SUBSCRIPTIONS and a PUBLICATIONS section.
  std::string text(const std::string& app_name) const;

 private:
  std::vector<Entry> pubs_;
  std::vector<Entry> subs_;
};
