// XYRangePulse: a circle that grows from the centre to `radius` and fades linearly over
// `duration` seconds (users guide 46.8.6), posted as VIEW_RANGE_PULSE:
//   x=99.2,y=68.9,radius=50,duration=6,fill=0.9,label=archie_ping,edge_color=white,
//   fill_color=white,time=2700438154.35,edge_size=1
// The geometry library has no parser for it, so it lives with the scene that draws it.
#pragma once

#include <optional>
#include <string>

#include "XYObject.h"

class XYRangePulse : public XYObject {
 public:
  double x = 0, y = 0;
  double radius = 40;
  double duration = 15;  // seconds (guide 46.8.6)
  double fill = 0.25;    // opacity at the start, fading to 0
  double linger = 0;     // seconds the full-size ring stays after growing

  // Radius and opacity `elapsed` seconds after the pulse began; nothing once it is over.
  struct Frame {
    double radius;
    double opacity;  // 1 at the start, 0 at the end
  };
  std::optional<Frame> frameAt(double elapsed) const;
  std::string get_spec() const;
};

// Nothing without x, y and radius, or with a field no pulse has.
std::optional<XYRangePulse> stringToRangePulse(const std::string& spec);
