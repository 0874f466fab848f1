// NodeRecord: one node report (users guide 52.2) and its two serializations, the
// comma-separated KEY=VAL form of NODE_REPORT_LOCAL and the JSON form; the parser detects
// which one it is given.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

struct NodeRecord {
  std::string name;
  std::optional<double> x, y, lat, lon, speed, heading, depth, yaw, time, length, beam;
  std::string type;
  std::string color;
  std::string group;
  std::string mode;
  std::string allstop;
  std::string load_warning;
  std::optional<unsigned long> index;
  // Static and dynamic riders, in output order, already formatted.
  std::vector<std::pair<std::string, std::string>> extras;

  // "NAME=alpha,X=51.71,Y=-35.5,SPD=2,HDG=118.85,DEP=4.63,LAT=...,LON=...,TYPE=UUV,..."
  std::string getSpec() const;
  // {"NAME": "alpha", "X": 51.71, ...}: strings quoted, numbers bare.
  std::string getJSON() const;
};

// Either serialization; nothing if it is neither or lacks a NAME.
std::optional<NodeRecord> stringToNodeRecord(const std::string& report);
