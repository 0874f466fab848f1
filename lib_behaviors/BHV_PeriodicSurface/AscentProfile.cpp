#include "AscentProfile.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"

std::optional<AscentGrade> parseAscentGrade(const std::string& text) {
  const std::string grade = tolower(stripBlankEnds(text));
  if (grade == "fullspeed") return AscentGrade::FullSpeed;
  if (grade == "linear") return AscentGrade::Linear;
  if (grade == "quadratic") return AscentGrade::Quadratic;
  if (grade == "quasi") return AscentGrade::Quasi;
  return std::nullopt;
}

double AscentProfile::speedAt(double depth) const {
  if (depth <= zero_speed_depth) return 0;
  if (grade == AscentGrade::FullSpeed) return start_speed;
  const double climb = start_depth - zero_speed_depth;
  // Started at or above zero_speed_depth (and sunk since): no reduction to scale over.
  if (climb <= 0) return start_speed;
  const double f = std::clamp((depth - zero_speed_depth) / climb, 0.0, 1.0);
  switch (grade) {
    case AscentGrade::Quadratic:
      return start_speed * f * f;
    case AscentGrade::Quasi:
      return start_speed * std::pow(f, 1.5);
    default:
      return start_speed * f;
  }
}
