// The desired speed during BHV_PeriodicSurface's ascent (guide ch. 28.2.5-28.2.7): it starts
// at the ascent speed and is zero from zero_speed_depth up, slowing as ascent_grade says.
#pragma once

#include <optional>
#include <string>

enum class AscentGrade { FullSpeed, Linear, Quadratic, Quasi };

// "fullspeed", "linear", "quadratic", "quasi", in any case; nullopt otherwise.
std::optional<AscentGrade> parseAscentGrade(const std::string& text);

struct AscentProfile {
  AscentGrade grade = AscentGrade::Linear;
  double start_speed = 0;  // at the outset of the ascent
  double start_depth = 0;  // the depth noted at the outset of the ascent
  double zero_speed_depth = 0;

  // fullspeed: start_speed until zero_speed_depth. The others scale start_speed by the
  // remaining fraction f of the climb from start_depth to zero_speed_depth: linear f,
  // quadratic f^2 (quicker initial reduction), quasi f^1.5 (between the two; the guide
  // gives no formula for either curve).
  double speedAt(double depth) const;
};
