#include "GenObstaclesOptions.h"

#include "MBUtils.h"
#include "XYFormatUtils.h"

std::optional<GenObstaclesOptions> GenObstaclesOptions::parse(const std::vector<std::string>& args,
                                                              std::string& error) {
  GenObstaclesOptions o;
  o.spec.amount = 1;
  o.command = "gen_obstacles";
  bool have_poly = false;
  for (const std::string& arg : args) {
    o.command += " " + arg;
    std::string value = arg;
    const std::string name = biteString(value, '=');
    auto number = [&](double& target, bool positive) {
      if ((positive ? setPosDoubleOnString(target, value) : setNonNegDoubleOnString(target, value)))
        return true;
      error = "bad value for " + name + ": " + value;
      return false;
    };
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--version" || arg == "-v") {
      o.version = true;
    } else if (arg == "--meter") {
      o.spec.snap = 1;
    } else if (name == "--poly" || name == "--polygon") {
      o.spec.region = string_to_poly(value);
      if (o.spec.region.size() < 3) {
        error = "the region is not a convex polygon: " + value;
        return std::nullopt;
      }
      have_poly = true;
    } else if (name == "--amt") {
      if (!setUIntOnString(o.spec.amount, value)) {
        error = "bad value for --amt: " + value;
        return std::nullopt;
      }
    } else if (name == "--min_size") {
      if (!number(o.spec.min_size, true)) return std::nullopt;
    } else if (name == "--max_size") {
      if (!number(o.spec.max_size, true)) return std::nullopt;
    } else if (name == "--min_range") {
      if (!number(o.spec.min_range, false)) return std::nullopt;
    } else if (name == "--seed") {
      unsigned int seed = 0;
      if (!setUIntOnString(seed, value)) {
        error = "bad value for --seed: " + value;
        return std::nullopt;
      }
      o.seed = seed;
    } else {
      error = "unknown argument: " + arg;
      return std::nullopt;
    }
  }
  if (o.help || o.version) return o;
  if (!have_poly) {
    error = "no region given (--poly=x,y:x,y:...)";
    return std::nullopt;
  }
  const std::string why = checkGenSpec(o.spec);
  if (!why.empty()) {
    error = why;
    return std::nullopt;
  }
  return o;
}

ObstacleField genObstaclesField(const GenObstaclesOptions& options, std::mt19937& rng) {
  ObstacleField field;
  field.command = options.command;
  field.region = options.spec.region;
  field.min_range = options.spec.min_range;
  field.min_size = options.spec.min_size;
  field.max_size = options.spec.max_size;
  field.obstacles = generateObstacles(options.spec, rng);
  return field;
}
