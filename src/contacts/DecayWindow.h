// Extrapolating a contact between its reports (users guide 15.4, Fig. 57; 49.11 `decay`):
// the contact keeps its reported heading, and its speed, unchanged until `start` seconds
// after the report, decays linearly to zero at `end` seconds, so the extrapolated position
// stops moving from then on. "0,0" turns extrapolation off.
#pragma once

#include <string>

#include "MotionState.h"

struct DecayWindow {
  double start = 15;
  double end = 30;

  // "15,30" (seconds, 0 <= start <= end); false and unchanged for anything else.
  bool set(const std::string& text);
  std::string spec() const;  // "15,30"
};

// The contact `elapsed` seconds after the report `reported` (negative counts as 0); the
// speed of the result is the decayed speed at that moment.
MotionState extrapolate(const MotionState& reported, double elapsed, const DecayWindow& decay);
