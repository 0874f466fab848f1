// Access to the mission file in the shape of the original CMOOSApp::m_MissionReader
// (GetConfiguration, GetConfigurationParam, GetValue), over our MissionFile. Unlike the
// original's list read, GetConfiguration returns "name=value" lines in file order with
// blank ends trimmed and internal white space kept; GetConfigurationWithLines adds the line
// numbers that warnings need.
#pragma once

#include <list>
#include <optional>
#include <string>
#include <vector>

#include "MissionFile.h"

using STRING_LIST = std::list<std::string>;

class MissionReader {
 public:
  void SetFile(MissionFile file, const std::string& app_name);
  bool IsOpen() const { return file_.has_value(); }
  std::string GetFileName() const { return file_ ? file_->path() : std::string(); }
  // An empty file when none was loaded, so callers need not test.
  const MissionFile& File() const;

  // The block of `app` as "name=value" strings; false if there is no such block.
  bool GetConfiguration(const std::string& app, STRING_LIST& params) const;
  std::vector<ConfigParam> GetConfigurationWithLines(const std::string& app) const;

  // Single lookups in this app's own block (first occurrence, name case-insensitive).
  bool GetConfigurationParam(const std::string& name, std::string& value) const;
  bool GetConfigurationParam(const std::string& name, double& value) const;
  bool GetConfigurationParam(const std::string& name, int& value) const;
  bool GetConfigurationParam(const std::string& name, bool& value) const;

  // Global lookups (first `name = value` anywhere, white space removed).
  bool GetValue(const std::string& name, std::string& value) const;
  bool GetValue(const std::string& name, double& value) const;
  bool GetValue(const std::string& name, bool& value) const;

 private:
  std::optional<MissionFile> file_;
  std::string app_name_;
};
