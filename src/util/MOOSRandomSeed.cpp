#include "MOOSRandomSeed.h"

#include <atomic>
#include <random>

namespace {
std::atomic<bool> g_fixed{false};
std::atomic<uint32_t> g_base{0};
}  // namespace

void SetMOOSRandomSeedBase(uint32_t base) {
  g_base.store(base);
  g_fixed.store(true);
}

void ClearMOOSRandomSeedBase() { g_fixed.store(false); }

uint32_t MOOSRandomSeed(const std::string& salt) {
  if (!g_fixed.load()) return std::random_device{}();
  // FNV-1a over the salt, mixed with the base: the same inputs give the same seed on every
  // machine (std::hash need not).
  uint64_t h = 1469598103934665603ull ^ (uint64_t{g_base.load()} * 0x9E3779B97F4A7C15ull);
  for (unsigned char ch : salt) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return static_cast<uint32_t>(h ^ (h >> 32));
}
