// Brings the vehicle to the surface every `period` seconds and holds it there until an
// event (typically a GPS fix) is marked (guide ch. 28). The mode logic is SurfaceCycle, the
// ascent speed AscentProfile; this class reads the buffer, posts status and builds the
// objective function.
#include <optional>

#include "AscentProfile.h"
#include "BuildUtils.h"
#include "DepthLimitFunction.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "MarkWatcher.h"
#include "OF_Coupler.h"
#include "SurfaceCycle.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_PeriodicSurface : public IvPBehavior {
 public:
  explicit BHV_PeriodicSurface(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "periodic_surface");
    m_domain = subDomain(m_domain, m_domain.hasDomain("speed") ? "depth,speed" : "depth");
    addInfoVars("NAV_DEPTH, NAV_SPEED, GPS_UPDATE_RECEIVED");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    double number = 0;
    const bool non_neg = setNonNegDoubleOnString(number, value);
    if (param == "period" || param == "max_time_at_surface") {
      if (!non_neg) return refuse("a non-negative number of seconds");
      if (param == "period")
        m_cycle.setPeriod(number);
      else
        m_cycle.setMaxTimeAtSurface(number);
      return true;
    }
    if (param == "zero_speed_depth") {
      if (!non_neg) return refuse("a non-negative depth in meters");
      m_zero_speed_depth = number;
      m_cycle.setSurfaceDepth(number);
      return true;
    }
    if (param == "ascent_speed") {
      // Negative (the guide's default -1) means: the speed noted when the ascent begins.
      if (!setDoubleOnString(number, value)) return refuse("a speed in m/s, or -1");
      m_ascent_speed = number < 0 ? std::nullopt : std::optional<double>(number);
      return true;
    }
    if (param == "ascent_grade") {
      const auto grade = parseAscentGrade(value);
      if (!grade) return refuse("fullspeed, linear, quadratic or quasi");
      m_profile.grade = *grade;
      return true;
    }
    if (param == "mark_variable") return setMarkVar(m_mark, value);
    if (param == "acomms_mark_variable") return setMarkVar(m_acomms_mark, value);
    if (param == "pending_status_var") return setVarName(m_pending_var, value);
    if (param == "atsurface_status_var") return setVarName(m_atsurface_var, value);
    return false;
  }

  // The period clock runs regardless of the run conditions (guide ch. 28.3).
  void onIdleState() override { advance(false); }

  IvPFunction* onRunState() override {
    const SurfaceMode mode = advance(true);
    if (mode != SurfaceMode::Ascending && mode != SurfaceMode::AtSurface) return nullptr;
    return buildFunction();
  }

 private:
  bool refuse(const std::string& expected) {
    setParamError("expected " + expected);
    return false;
  }

  bool setVarName(std::string& name, const std::string& value) {
    return setNonWhiteVarOnString(name, value) ||
           refuse("a MOOS variable name without white space");
  }

  bool setMarkVar(MarkWatcher& mark, const std::string& value) {
    std::string var;
    if (!setVarName(var, value)) return false;
    mark = MarkWatcher(var);
    addInfoVars(var);
    return true;
  }

  SurfaceMode advance(bool running) {
    const double now = getBufferCurrTime();
    bool ok = false;
    const double depth = getBufferDoubleVal("NAV_DEPTH", ok);
    const std::optional<double> observed_depth = ok ? std::optional<double>(depth) : std::nullopt;
    // Both watchers must see every iteration, so neither short-circuits the other.
    const bool gps = m_info_buffer && m_mark.changed(*m_info_buffer);
    const bool acomms = m_info_buffer && m_acomms_mark.changed(*m_info_buffer);
    const SurfaceMode mode = m_cycle.update(now, running, observed_depth, gps || acomms);
    if (m_cycle.ascentBegan()) planAscent(observed_depth);
    m_depth = observed_depth;
    postIntMessage(m_pending_var, m_cycle.pendingSecs(now));
    postIntMessage(m_atsurface_var, m_cycle.secsAtSurface(now));
    return mode;
  }

  void planAscent(std::optional<double> depth) {
    bool ok = false;
    const double speed = getBufferDoubleVal("NAV_SPEED", ok);
    m_profile.start_speed = m_ascent_speed.value_or(ok ? speed : 0);
    m_profile.start_depth = depth.value_or(m_zero_speed_depth);
    m_profile.zero_speed_depth = m_zero_speed_depth;
  }

  // Depth: only the surface has utility. Speed, when the domain has it: a narrow peak (the
  // ConstantSpeed defaults) at the ascent speed for the current depth.
  IvPFunction* buildFunction() {
    std::string warnings;
    IvPFunction* depth_ipf = buildDepthLimitFunction(m_domain, 0, 0, warnings);
    if (!depth_ipf || !m_domain.hasDomain("speed")) {
      if (!depth_ipf) postWMessage("BHV_PeriodicSurface " + m_descriptor + ": " + warnings);
      return depth_ipf;
    }
    // At the surface the vehicle waits with zero speed; with no depth known yet, the ascent
    // starts at its initial speed.
    double speed = 0;
    if (m_cycle.mode() == SurfaceMode::Ascending)
      speed = m_depth ? m_profile.speedAt(*m_depth) : m_profile.start_speed;
    ZAIC_PEAK zaic(subDomain(m_domain, "speed"), "speed");
    zaic.setSummit(speed);
    zaic.setPeakWidth(0);
    zaic.setBaseWidth(0.2);
    zaic.setSummitDelta(0);
    OF_Coupler coupler;
    IvPFunction* ipf = coupler.couple(depth_ipf, zaic.extractIvPFunction());
    if (!ipf) postWMessage("BHV_PeriodicSurface " + m_descriptor + ": " + coupler.getWarnings());
    return ipf;
  }

  SurfaceCycle m_cycle;
  AscentProfile m_profile;
  MarkWatcher m_mark{"GPS_UPDATE_RECEIVED"};
  MarkWatcher m_acomms_mark;
  std::optional<double> m_ascent_speed;
  std::optional<double> m_depth;
  double m_zero_speed_depth = 0;
  std::string m_pending_var = "PENDING_SURFACE";
  std::string m_atsurface_var = "TIME_AT_SURFACE";
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_PeriodicSurface(domain);
}
