#include "MissionHash.h"

#include <cstdio>
#include <ctime>
#include <iterator>
#include <vector>

#include "MBUtils.h"

namespace {

// Short, harmless, easy to say over a radio: the point of the words is that two people can
// compare hashes at a glance.
constexpr const char* kWords[] = {
    "ABLE", "ACID", "AQUA", "ARCH", "ARMY", "AXIS", "BAKE", "BALD", "BARN", "BEAM", "BELL", "BIRD",
    "BLUE", "BOAT", "BOLD", "BOLT", "BUOY", "CALM", "CAPE", "CARD", "CASK", "CAVE", "CLAY", "COAL",
    "COIN", "COLD", "CORE", "CRAB", "DARK", "DAWN", "DEER", "DESK", "DIAL", "DOCK", "DOVE", "DRUM",
    "DUNE", "DUSK", "EAST", "ECHO", "EDGE", "EPIC", "FARM", "FAST", "FERN", "FISH", "FLAG", "FOAM",
    "FORK", "GALE", "GATE", "GLOW", "GOLD", "GULF", "HALO", "HARP", "HAWK", "HELM", "HILL", "HUSK",
    "ICED", "IRON", "ISLE", "JADE", "JAZZ", "KEEL", "KELP", "KIND", "KITE", "KNOT", "LAKE", "LAMP",
    "LARK", "LEAF", "LIME", "LION", "LOFT", "LUSH", "MAST", "MEEK", "MILK", "MINT", "MIST", "MOON",
    "MOSS", "NEAR", "NEST", "NOON", "OAKS", "OPAL", "OVAL", "PALM", "PEAK", "PIER", "PINE", "POND",
    "PORT", "RAFT", "RAIN", "REEF", "ROPE", "ROSE", "RUBY", "SAFE", "SAIL", "SALT", "SAND", "SEAL",
    "SHIP", "SILK", "SNOW", "SOFT", "STAR", "SWAN", "TIDE", "TIME", "TOWN", "TUNA", "VASE", "VINE",
    "WARM", "WAVE", "WEST", "WIND", "WING", "WOLF", "YARD", "ZINC"};

std::string pick(std::mt19937& rng) {
  return kWords[std::uniform_int_distribution<size_t>(0, std::size(kWords) - 1)(rng)];
}

}  // namespace

MissionHash MissionHash::generate(double unix_time, std::mt19937& rng) {
  const std::time_t t = static_cast<std::time_t>(unix_time);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%y%m%d-%H%M", &local);
  const char letter = static_cast<char>('A' + std::uniform_int_distribution<int>(0, 25)(rng));
  MissionHash h;
  h.hash = std::string(stamp) + letter + "-" + pick(rng) + "-" + pick(rng);
  h.utc = doubleToString(unix_time, 2);
  return h;
}

MissionHash MissionHash::fromPosting(const std::string& posting) {
  MissionHash h;
  if (!tokParse(posting, "mhash", ',', '=', h.hash)) h.hash = stripBlankEnds(posting);
  tokParse(posting, "utc", ',', '=', h.utc);
  return h;
}

std::string MissionHash::posting() const { return "mhash=" + hash + ",utc=" + utc; }

std::string MissionHash::shortForm() const {
  const std::vector<std::string> parts = parseString(hash, '-');
  if (parts.size() < 2) return hash;
  return parts[parts.size() - 2] + "-" + parts.back();
}

std::string MissionHash::longShort() const {
  const std::vector<std::string> parts = parseString(hash, '-');
  if (parts.size() < 3 || parts[parts.size() - 3].empty()) return shortForm();
  return parts[parts.size() - 3].back() + ("-" + shortForm());
}
