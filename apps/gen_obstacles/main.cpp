// gen_obstacles: a random field of octagon obstacles in a convex region, printed as the
// obstacle file uFldObstacleSim reads (users guide 61.2.4). Redirect it to a file:
//   gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 --min_range=10 > obs.txt
#include <iostream>
#include <random>

#include "GenObstaclesOptions.h"

namespace {
void help(std::ostream& out) {
  out << "Usage: gen_obstacles --poly=x,y:x,y:... [OPTIONS]\n\n"
      << "Prints an obstacle file: up to --amt octagons of random size, each wholly inside\n"
      << "the convex region and at least --min_range from every other.\n\n"
      << "Options:\n"
      << "  --poly=x,y:x,y:...  The obstacle region, convex (also --polygon=)\n"
      << "  --amt=N             How many obstacles, at most (default 1)\n"
      << "  --min_size=M        Least octagon radius, centre to vertex (default 1)\n"
      << "  --max_size=M        Greatest octagon radius (default 6)\n"
      << "  --min_range=M       Least distance between obstacles (default 10)\n"
      << "  --meter             Vertices to whole metres (default 0.1 m)\n"
      << "  --seed=N            Repeatable fields (ours)\n"
      << "  --help, -h          This help\n"
      << "  --version, -v       The release\n";
}
}  // namespace

int main(int argc, char* argv[]) {
  std::string error;
  auto options = GenObstaclesOptions::parse({argv + 1, argv + argc}, error);
  if (!options) {
    std::cerr << "gen_obstacles: " << error << "\n";
    return 1;
  }
  if (options->help) return help(std::cout), 0;
  if (options->version)
    return std::cout << "gen_obstacles (moosivp) " << MOOSIVP_VERSION << "\n", 0;
  std::mt19937 rng(options->seed ? *options->seed : std::random_device{}());
  const ObstacleField field = genObstaclesField(*options, rng);
  std::cout << obstacleFileText(field);
  const size_t made = field.obstacles.size();
  if (made < options->spec.amount)
    std::cerr << "gen_obstacles: the region holds only " << made << " of " << options->spec.amount
              << " obstacles\n";
  return 0;
}
