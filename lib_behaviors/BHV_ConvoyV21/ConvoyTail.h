// The marker tail of the convoy behavior (users guide 43.2, 43.7): past positions of the
// lead dropped every inter_mark_range metres, the oldest (aft) marker the one ownship drives
// to, trimmed to tail_length_max, captured within capture_radius (or within slip_radius once
// the marker falls behind), and the convoy range and alignment metrics along it.
#pragma once

#include <deque>
#include <optional>
#include <vector>

struct ConvoyMarker {
  double x = 0;
  double y = 0;
  unsigned int id = 0;
};

struct ConvoyTailSettings {
  double inter_mark_range = 10;
  double tail_length_max = 150;
  double capture_radius = 5;
  double slip_radius = 20;
};

class ConvoyTail {
 public:
  ConvoyTailSettings& settings() { return m_settings; }
  const ConvoyTailSettings& settings() const { return m_settings; }

  // The lead at (x,y): a new marker when it is more than inter_mark_range from the newest;
  // the aft markers the tail length then leaves beyond tail_length_max are dropped and
  // returned.
  std::vector<ConvoyMarker> addLeadPosition(double x, double y);
  // Ownship at (x,y): the aft marker, dropped and returned, if captured.
  std::optional<ConvoyMarker> checkCapture(double x, double y);

  const std::deque<ConvoyMarker>& markers() const { return m_markers; }
  bool empty() const { return m_markers.empty(); }
  const ConvoyMarker& aft() const { return m_markers.front(); }

  // The segments between markers plus the lead's range to the newest one.
  double tailLength() const;
  // tailLength() plus ownship's range to the aft marker (the direct range without markers).
  double convoyRange(double osx, double osy) const;

  // Ownship to the aft marker.
  double tailRange(double osx, double osy) const;
  // 180 minus the angle at the aft marker between ownship and the next marker (0: in line).
  double tailAngle(double osx, double osy) const;
  // Distance from ownship to the tail (markers as a line, with the recently retired ones).
  double trackError(double osx, double osy) const;

 private:
  double m_lead_x = 0, m_lead_y = 0;
  bool m_have_lead = false;
  std::deque<ConvoyMarker> m_markers;  // aft (oldest) first
  std::deque<ConvoyMarker> m_ghosts;   // the last few captured, for the track error
  unsigned int m_next_id = 0;
  ConvoyTailSettings m_settings;
};
