// The sequence of target depths of BHV_GoToDepth (guide ch. 33): each depth held for its
// time once achieved, the whole sequence run repeat+1 times.
#pragma once

#include <string>
#include <vector>

class DepthSchedule {
 public:
  struct Level {
    double depth = 0;
    double hold = 0;  // seconds at depth once achieved
  };
  struct Step {
    bool captured = false;  // a depth was just achieved (its hold time starts now)
    bool finished = false;  // the last hold of the last pass is over; else steer to target()
  };

  // "d1,t1:d2,t2:..." with a missing time 0 ("depth=20" is valid); false on anything else.
  bool setLevels(const std::string& spec);
  void setCaptureDelta(double delta) { m_capture_delta = delta; }
  void setRepeat(int repeat) { m_repeat = repeat; }

  // One iteration at `depth` and time `now`. A depth is achieved within capture_delta of
  // it, or when it lies between the previous iteration's depth and this one. A finished
  // hold moves to the next depth, whose capture is checked at the next iteration.
  Step update(double depth, double now);
  // Back to the first depth of the first pass (a perpetual behavior's completion).
  void reset();
  // After an idle spell the last depth seen is stale: no crossing is inferred from it.
  void forgetPreviousDepth() { m_have_prev = false; }

  bool empty() const { return m_levels.empty(); }
  double target() const { return m_levels.empty() ? 0 : m_levels[m_index].depth; }
  bool captured() const { return m_captured; }

 private:
  std::vector<Level> m_levels;
  double m_capture_delta = 1;
  int m_repeat = 0;

  size_t m_index = 0;
  int m_pass = 0;
  bool m_captured = false;
  double m_captured_at = 0;
  bool m_have_prev = false;
  double m_prev_depth = 0;
};
