// The helm's own state, posted to IVPHELM_STATE every iteration (guide §5.2).
#pragma once

#include <string>

enum class HelmState { Drive, Park, Malconfig };

inline std::string helmStateName(HelmState state) {
  switch (state) {
    case HelmState::Drive: return "DRIVE";
    case HelmState::Park: return "PARK";
    case HelmState::Malconfig: return "MALCONFIG";
  }
  return "MALCONFIG";
}
