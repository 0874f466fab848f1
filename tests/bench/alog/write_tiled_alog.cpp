// Writes a big log for benchmarks run from scripts (tests/bench/lockstep/lockstep_bench.sh):
// copies of a real .alog end to end, shifted in time (TiledAlog.h).
//   write_tiled_alog SOURCE.alog OUT.alog SIZE_MB
#include <cstdlib>
#include <iostream>

#include "TiledAlog.h"

int main(int argc, char** argv) {
  if (argc != 4 || std::atol(argv[3]) <= 0) {
    std::cerr << "usage: write_tiled_alog SOURCE.alog OUT.alog SIZE_MB\n";
    return 2;
  }
  const double span = writeTiledAlog(argv[1], argv[2], std::atol(argv[3]) * 1000000ull);
  std::cout << "log_seconds=" << span << "\n";
  return 0;
}
