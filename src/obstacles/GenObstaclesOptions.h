// gen_obstacles' command line (users guide 61.2.4):
//   gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 --min_size=1
//                 --max_size=6 --min_range=10 [--meter] [--seed=N]
// --meter rounds the vertices to whole metres (default 0.1 m); --seed (ours) repeats a field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ObstacleFile.h"
#include "ObstacleGenerator.h"

struct GenObstaclesOptions {
  ObstacleGenSpec spec;
  std::optional<unsigned int> seed;
  bool help = false;
  bool version = false;
  std::string command;  // "gen_obstacles <the arguments as given>", for the file's first line

  // Nothing, with `error` set, for an unknown option, a bad value or a missing --poly.
  static std::optional<GenObstaclesOptions> parse(const std::vector<std::string>& args,
                                                  std::string& error);
};

// The field for the options, generated with `rng`: the command, the header values and the
// obstacles (obstacleFileText() gives the file).
ObstacleField genObstaclesField(const GenObstaclesOptions& options, std::mt19937& rng);
