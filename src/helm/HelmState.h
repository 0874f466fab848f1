// The helm's own state, posted to IVPHELM_STATE every iteration (guide §5.2, §5.7).
#pragma once

#include <string>

// Standby: a standby helm waiting for the primary's heartbeat to stop. Disabled: a primary
// that found another helm driving; it stays silent for good.
enum class HelmState { Drive, Park, Malconfig, Standby, Disabled };

// The posted value; a standby helm that took over drives as "DRIVE+" / "PARK+".
inline std::string helmStateName(HelmState state, bool took_over = false) {
  switch (state) {
    case HelmState::Drive:
      return took_over ? "DRIVE+" : "DRIVE";
    case HelmState::Park:
      return took_over ? "PARK+" : "PARK";
    case HelmState::Malconfig:
      return "MALCONFIG";
    case HelmState::Standby:
      return "STANDBY";
    case HelmState::Disabled:
      return "DISABLED";
  }
  return "MALCONFIG";
}
