// Circles a convex polygon's vertices over and over (guide ch. 26): acquires the polygon
// from outside or inside, recovers after being pushed off, can be moved or re-shaped at run
// time, posts LOITER_* status and a course x speed function toward the next vertex.
#pragma once

#include <optional>
#include <string>

#include "CruiseSpeed.h"
#include "IvPBehavior.h"
#include "LoiterEngine.h"
#include "VisualHints.h"

class BHV_Loiter : public IvPBehavior {
 public:
  explicit BHV_Loiter(IvPDomain domain);
  bool setParam(std::string param, std::string value) override;
  IvPFunction* onRunState() override;
  void onIdleState() override;
  void onCompleteState() override;

 private:
  bool setPolygon(const std::string& value);
  bool setClockwise(const std::string& value);
  // A centre coordinate given before any polygon waits for one.
  void assignCenter(std::optional<double> x, std::optional<double> y);
  void activate(double osx, double osy);
  void postStatus(double osx, double osy);
  void postViewPolygon();
  void postViewPoint(bool active);
  IvPFunction* buildFunction(double osx, double osy);
  std::string suffixed(const std::string& var) const { return var + m_post_suffix; }

  LoiterEngine m_engine;
  bool m_clockwise_best = false;
  bool m_center_activate = false;
  std::optional<double> m_pending_cx;
  std::optional<double> m_pending_cy;
  CruiseSpeed m_speed;
  std::string m_post_suffix;
  VisualHints m_hints;

  bool m_idle = true;  // not running since the last idle spell (or ever): activate next run
};
