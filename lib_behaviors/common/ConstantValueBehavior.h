// Shared core of BHV_ConstantHeading, BHV_ConstantSpeed and BHV_ConstantDepth: a ZAIC_PEAK
// preference for one value of one decision variable (guide ch. 29-31).
#pragma once

#include <optional>
#include <string>

#include "IvPBehavior.h"

struct ConstantValueSpec {
  std::string domain_var;      // "course", "speed", "depth"
  std::string value_param;     // "heading", "speed", "depth"
  std::string nav_var;         // the observed value: NAV_HEADING, NAV_SPEED, NAV_DEPTH
  std::string mismatch_param;  // "heading_mismatch_var"...
  double peakwidth = 0;
  double basewidth = 0;
  double summitdelta = 0;
  bool wrap = false;  // headings: distances wrap around 360
  // Also post the mismatch while idle. The original's ConstantDepth does (the guide says
  // "only when running"); missions pick their first mode from it.
  bool mismatch_while_idle = false;
};

class ConstantValueBehavior : public IvPBehavior {
 public:
  ConstantValueBehavior(IvPDomain domain, ConstantValueSpec spec);
  bool setParam(std::string param, std::string value) override;
  IvPFunction* onRunState() override;
  void onIdleState() override;

 protected:
  // Desired minus observed (wrapped into (-180, 180] for headings); nullopt until the
  // observed value is known.
  std::optional<double> mismatch() const;

 private:
  void postMismatch();

  ConstantValueSpec m_spec;
  double m_desired = 0;
  std::string m_mismatch_var;
};
