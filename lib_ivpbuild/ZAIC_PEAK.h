// One-variable functions with a preferred value (the summit) and a two-stage drop-off on
// either side, possibly several such peaks (guide ch. 10.1).
#pragma once

#include <string>
#include <vector>

#include "IvPFunction.h"
#include "ZAIC_Base.h"

// Each component has summit, peakwidth, basewidth (domain units) and summitdelta, minutil,
// maxutil (utility units). Utility is maxutil at the summit, falls linearly to
// maxutil-summitdelta at +-peakwidth, then to minutil at +-(peakwidth+basewidth).
// Components combine by max (default) or sum. Setters taking an index act on that
// component; an index that does not exist is fatal.
class ZAIC_PEAK : public ZAIC_Base {
 public:
  ZAIC_PEAK(IvPDomain domain, std::string varname);

  // Clips to the domain with a warning (not fatal); false only for a bad index. The shape
  // is still computed from the requested value, so an out-of-range summit with
  // summitinsist gives the guide's "highest speed gets maxutil" (ch. 10.1.4, case 2).
  bool setSummit(double val, int index = 0);
  // Negative widths are fatal.
  bool setPeakWidth(double val, int index = 0);
  bool setBaseWidth(double val, int index = 0);
  // Negative is fatal; above maxutil-minutil is clipped with a warning.
  bool setSummitDelta(double val, int index = 0);
  // min >= max is fatal; an existing summitdelta above the new range is clipped.
  bool setMinMaxUtil(double min, double max, int index = 0);
  bool setParams(double summit, double peakwidth, double basewidth, double summitdelta,
                 double minutil, double maxutil, int index = 0);
  // Instance-wide flags. summitinsist (default true): a component whose peak falls between
  // or beyond the domain's points, leaving every point at minutil, still gives maxutil to
  // the point nearest its summit. valuewrap (default false): distances wrap around the
  // domain, as for headings.
  void setSummitInsist(bool val) { m_summit_insist = val; }
  void setValueWrap(bool val) { m_value_wrap = val; }

  // Adds a component (summit 0, widths 0, summitdelta 50, minutil 0, maxutil 100) and
  // returns its index; the first call returns 1.
  int addComponent();
  int getComponentCount() const { return static_cast<int>(m_comps.size()); }
  // "summit", "peakwidth", "basewidth", "summitdelta", "minutil", "maxutil"; 0 if unknown.
  double getParam(const std::string& param, int index = 0) const;

  // New function (caller owns it) combining the components by max, or by sum when
  // maxval is false; null after a fatal error.
  IvPFunction* extractIvPFunction(bool maxval = true);

 private:
  struct Component {
    double summit = 0;
    double requested_summit = 0;
    double peakwidth = 0;
    double basewidth = 0;
    double summitdelta = 50;
    double minutil = 0;
    double maxutil = 100;
  };
  bool checkIndex(int index, const char* setter);
  double summitDistance(double x, double summit) const;
  double utility(const Component& c, double x) const;

  std::vector<Component> m_comps;
  bool m_summit_insist = true;
  bool m_value_wrap = false;
};
