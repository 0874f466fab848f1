#include "SessionName.h"

#include <random>

std::string randomSessionName(const std::string& base, int max_suffix) {
  std::random_device rd;
  return base + "_" + std::to_string(std::uniform_int_distribution<int>(0, max_suffix)(rd));
}
