// gen_obstacles' algorithm (users guide 61.2.4), also uFldObstacleSim's reset: up to
// `amount` octagons of random radius in [min_size, max_size], each wholly inside the convex
// region and at least min_range from every other one, labelled ob_<first_id>, ob_<first_id+1>...
#pragma once

#include <random>
#include <string>
#include <vector>

#include "ObstacleSpec.h"
#include "XYPolygon.h"

struct ObstacleGenSpec {
  XYPolygon region;
  unsigned int amount = 0;
  double min_size = 1;
  double max_size = 6;
  double min_range = 10;
  double snap = 0.1;  // vertices rounded to this (gen_obstacles --meter: 1)
  unsigned int first_id = 0;
  // Placement tries per obstacle before the generator gives up on the rest (a full region).
  unsigned int tries = 2000;
};

// Why a spec cannot work ("" when it can): a region that is not convex, sizes out of order...
std::string checkGenSpec(const ObstacleGenSpec& spec);

// As many obstacles as fit, up to spec.amount (fewer when the region fills up).
std::vector<ObstacleSpec> generateObstacles(const ObstacleGenSpec& spec, std::mt19937& rng);
