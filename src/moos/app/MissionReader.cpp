#include "MissionReader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>

#include "MBUtils.h"

void MissionReader::SetFile(MissionFile file, const std::string& app_name) {
  file_ = std::move(file);
  app_name_ = app_name;
}

const MissionFile& MissionReader::File() const {
  static const MissionFile empty = MissionFile::fromString("", "");
  return file_ ? *file_ : empty;
}

bool MissionReader::GetConfiguration(const std::string& app, STRING_LIST& params) const {
  if (!file_ || !file_->hasBlock(app)) return false;
  for (const ConfigParam& p : file_->block(app)) params.push_back(p.name + "=" + p.value);
  return true;
}

std::vector<ConfigParam> MissionReader::GetConfigurationWithLines(const std::string& app) const {
  return file_ ? file_->block(app) : std::vector<ConfigParam>{};
}

bool MissionReader::GetConfigurationParam(const std::string& name, std::string& value) const {
  if (!file_) return false;
  auto v = file_->blockValue(app_name_, name);
  if (!v) return false;
  value = *v;
  return true;
}

bool MissionReader::GetConfigurationParam(const std::string& name, double& value) const {
  std::string s;
  // As the original: the value must start with a digit or '-' (essentials §1.3).
  if (!GetConfigurationParam(name, s) || s.empty() ||
      !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-'))
    return false;
  value = std::atof(s.c_str());
  return true;
}

bool MissionReader::GetConfigurationParam(const std::string& name, int& value) const {
  std::string s;
  if (!GetConfigurationParam(name, s)) return false;
  // atoi's reading, as the original's, through strtol: atoi is undefined past int's range.
  const long v = std::strtol(s.c_str(), nullptr, 10);
  value = static_cast<int>(
      std::clamp<long>(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  return true;
}

bool MissionReader::GetConfigurationParam(const std::string& name, bool& value) const {
  std::string s;
  if (!GetConfigurationParam(name, s)) return false;
  value = MOOSStrCmp(s, "true") || (isNumber(s) && std::atof(s.c_str()) > 0);
  return true;
}

bool MissionReader::GetValue(const std::string& name, std::string& value) const {
  if (!file_) return false;
  auto v = file_->global(name);
  if (!v) return false;
  value = *v;
  return true;
}

bool MissionReader::GetValue(const std::string& name, double& value) const {
  if (!file_) return false;
  auto v = file_->globalDouble(name);
  if (!v) return false;
  value = *v;
  return true;
}

bool MissionReader::GetValue(const std::string& name, bool& value) const {
  std::string s;
  if (!GetValue(name, s)) return false;
  value = MOOSStrCmp(s, "true") || (isNumber(s) && std::atof(s.c_str()) > 0);
  return true;
}
