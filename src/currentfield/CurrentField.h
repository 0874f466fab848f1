// A current field (users guide ch. 63): water current samples at positions, looked up at the
// vehicle's position. The guide does not give the file format; ours (docs/usimcurrent.md):
//
//   // comment                       blank lines and // comments are ignored
//   radius = 40                      samples farther away do not contribute (default: all do)
//   0, 0, 90, 0.5                    x, y, heading (compass degrees), magnitude (m/s)
//   x=50,y=0,ang=45,mag=0.3          the same as an XYVector spec (guide 71.7), xdot/ydot too
//
// The drift at a position is the inverse-distance weighted mean of the x and y components of
// the contributing samples (a sample at the position itself is taken as is).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "XYVector.h"

class CurrentField {
 public:
  // Parses the text of a field file; problems ("line 3: ...") are appended to `problems`
  // and the offending lines skipped.
  static CurrentField fromText(const std::string& text, std::vector<std::string>& problems);

  void addSample(const XYVector& sample) { m_samples.push_back(sample); }
  void setRadius(double radius) { m_radius = radius; }

  // Drift (x, y components in m/s) at the position; nothing if no sample is within range.
  std::optional<XYVector> driftAt(double x, double y) const;

  const std::vector<XYVector>& samples() const { return m_samples; }
  double radius() const { return m_radius; }  // negative: unlimited
  // USC_CFIELD_SUMMARY: "samples=3,radius=40" (radius=unlimited if not set).
  std::string summary() const;

 private:
  std::vector<XYVector> m_samples;
  double m_radius = -1;
};
