// Follows the lead vehicle's path (users guide ch. 43): a tail of markers dropped by the
// lead (ConvoyTail), ownship heading for the aft one, and a speed set by the convoy range
// through the correction modes of the speed policy (ConvoyPolicy), with compression. The
// function couples a course peak at the aft marker (ZAIC_PEAK) with a speed function peaked
// at the set speed whose ends the mode raises (ZAIC_Vector). Loaded as BHV_ConvoyV21 and as
// BHV_Convoy.
#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <utility>

#include "AngleUtils.h"
#include "BuildUtils.h"
#include "ConvoyPolicy.h"
#include "ConvoyTail.h"
#include "CourseSpeedCoupling.h"
#include "IvPContactBehavior.h"
#include "MBUtils.h"
#include "OF_Coupler.h"
#include "RelativeMotion.h"
#include "VarDataPair.h"
#include "XYPoint.h"
#include "ZAIC_PEAK.h"
#include "ZAIC_Vector.h"

namespace {

std::string num(double v, int precision = 2) { return doubleToStringX(v, precision); }

class BHV_ConvoyV21 : public IvPContactBehavior {
 public:
  explicit BHV_ConvoyV21(IvPDomain domain)
      : IvPContactBehavior(subDomain(domain, "course,speed")) {}

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    // "contact = unset_ok" (the guide's example) leaves the lead to a later update.
    if (param == "contact" && tolower(value) == "unset_ok") return true;
    if (IvPContactBehavior::setParam(param, value)) return true;
    ConvoyTailSettings& t = m_tail.settings();
    if (param == "capture_radius" || param == "radius")
      return setNonNegDoubleOnString(t.capture_radius, value);
    if (param == "slip_radius") return setNonNegDoubleOnString(t.slip_radius, value);
    if (param == "inter_mark_range") return setPosDoubleOnString(t.inter_mark_range, value);
    if (param == "tail_length_max" || param == "max_tail_length")
      return setPosDoubleOnString(t.tail_length_max, value);
    if (param == "full_stop_convoy_range") return setDoubleOnString(m_policy.full_stop, value);
    if (param == "slower_convoy_range") return setDoubleOnString(m_policy.slower, value);
    if (param == "ideal_convoy_range") return setDoubleOnString(m_policy.ideal, value);
    if (param == "faster_convoy_range") return setDoubleOnString(m_policy.faster, value);
    if (param == "full_lag_convoy_range") return setDoubleOnString(m_policy.full_lag, value);
    if (param == "lag_speed_delta") return setNonNegDoubleOnString(m_policy.lag_speed_delta, value);
    if (param == "compression") {
      double c = 0;
      if (!setNonNegDoubleOnString(c, value)) return false;
      m_compression = std::min(c, 0.9);  // capped (guide 43.4.2)
      return true;
    }
    if (param == "post_recap_verbose") return setBooleanOnString(m_recap_verbose, value);
    if (param == "convoy_flag" || param == "marker_flag") {
      auto flag = VarDataPair::parseFlag(value);
      if (!flag) return false;
      flag->key = "repeatable";
      (param == "convoy_flag" ? m_convoy_flags : m_marker_flags).push_back(*flag);
      return true;
    }
    if (param == "visual_hints" || param == "visual_hint") {
      for (const auto& part : parseString(value, ',')) {
        std::string v = stripBlankEnds(part);
        const std::string key = tolower(biteStringX(v, '='));
        if (key == "marker_color")
          m_marker_color = v;
        else if (key == "marker_label_color" || key == "marker_color_label")
          m_marker_label_color = v;
        else if (key == "marker_size" && setNonNegDoubleOnString(m_marker_size, v)) {
        } else
          return false;
      }
      return true;
    }
    return false;
  }

  void onSetParamComplete() override {
    IvPContactBehavior::onSetParamComplete();
    std::string why;
    if (!m_policy.valid(why)) {
      // Out of order at start-up makes the helm malconfigured; an update is refused.
      if (!m_configured) throw std::invalid_argument("convoy speed policy: " + why);
      m_policy = m_good_policy;
      postWMessage("Convoy policy update rejected: " + why);
    } else {
      m_good_policy = m_policy;
    }
    if (!m_configured && m_tail.settings().slip_radius < m_tail.settings().capture_radius)
      postWMessage("slip_radius is smaller than capture_radius");
    m_configured = true;
    m_policy_posted = false;
  }

  std::string expandMacros(std::string text) const override {
    const std::pair<const char*, std::string> macros[] = {
        {"$[AVG_SPD2]", num(leadAverage(2))},
        {"$[AVG_SPD5]", num(leadAverage(5))},
        {"$[COMP]", num(m_compression)},
        {"$[CONVOY_RNG]", num(m_convoy_range, 1)},
        {"$[IDEAL_RNG]", num(m_active.idealRange(), 1)},
        {"$[LEADER]", tolower(m_contact)},
        {"$[CMODE]", convoyModeName(m_mode)},
        {"$[SET_SPD]", num(m_set_speed)},
        {"$[RECAP]", recap()},
        {"$[TAIL_CNT]", uintToString(m_tail.markers().size())},
        {"$[TRK_ERR]", num(m_track_error)},
        {"$[ALIGNMENT]", num(m_alignment)}};
    for (const auto& [macro, value] : macros)
      if (text.find(macro) != std::string::npos) text = findReplace(text, macro, value);
    return IvPContactBehavior::expandMacros(text);
  }

  void onIdleState() override {
    IvPContactBehavior::onIdleState();
    for (const auto& m : m_tail.markers()) eraseMarker(m);
  }

  IvPFunction* onRunState() override {
    if (!updatePlatformInfo()) return nullptr;
    noteLeadSpeed();
    const ContactRecord& lead = m_cn_info;
    const std::optional<unsigned int> newest =
        m_tail.empty() ? std::nullopt : std::optional(m_tail.markers().back().id);
    bool recap_due = m_recap_verbose;
    for (const ConvoyMarker& m : m_tail.addLeadPosition(lead.x, lead.y)) {
      eraseMarker(m);
      recap_due = true;
    }
    if (!m_tail.empty() && m_tail.markers().back().id != newest.value_or(~0u))
      postMarker(m_tail.markers().back(), false);
    if (auto captured = m_tail.checkCapture(m_os.x, m_os.y)) {
      eraseMarker(*captured);
      postFlagList(m_marker_flags);
      recap_due = true;
    }
    if (!m_tail.empty()) postMarker(m_tail.aft(), true);

    m_active = m_policy.compressed(m_compression);
    const double direct = m_rel.range;
    m_convoy_range = m_tail.convoyRange(m_os.x, m_os.y);
    m_mode = m_active.mode(m_convoy_range, direct);
    m_set_speed = m_active.setSpeed(m_convoy_range, direct, lead.speed);
    updateMetrics();
    postPolicy();
    if (recap_due) postMessage("CONVOY_RECAP", recap());
    applyPriorityFraction(1);
    postFlagList(m_convoy_flags);
    postRunXFlags();
    return buildFunction();
  }

 private:
  IvPFunction* buildFunction() {
    const double course = m_tail.empty() ? relAng(m_os.x, m_os.y, m_cn.x, m_cn.y)
                                         : relAng(m_os.x, m_os.y, m_tail.aft().x, m_tail.aft().y);
    ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
    setTransitCoursePeak(crs, course);
    const IvPDomain sdom = subDomain(m_domain, "speed");
    const double vmax = sdom.getVarHigh(0);
    const auto [u0, umax] = convoyEndUtilities(m_mode);
    ZAIC_Vector spd(sdom, "speed");
    const double set = std::clamp(m_set_speed, 0.0, vmax);
    if (set <= 0) {
      spd.setDomainVals({0, vmax});
      spd.setRangeVals({100, umax});
    } else if (set >= vmax) {
      spd.setDomainVals({0, vmax});
      spd.setRangeVals({u0, 100});
    } else {
      spd.setDomainVals({0, set, vmax});
      spd.setRangeVals({u0, 100, umax});
    }
    IvPFunction* crs_ipf = crs.extractIvPFunction();
    IvPFunction* spd_ipf = spd.extractIvPFunction();
    if (!crs_ipf || !spd_ipf) {
      delete crs_ipf;
      delete spd_ipf;
      postWMessage("ZAIC problems: " + crs.getWarnings() + spd.getWarnings());
      return nullptr;
    }
    OF_Coupler coupler;
    return coupler.couple(crs_ipf, spd_ipf, 50, 50);
  }

  void noteLeadSpeed() {
    const double now = getBufferCurrTime();
    m_lead_speeds.emplace_back(now, m_cn_info.speed);
    while (!m_lead_speeds.empty() && now - m_lead_speeds.front().first > 5)
      m_lead_speeds.pop_front();
  }

  double leadAverage(double window) const {
    if (m_lead_speeds.empty()) return 0;
    const double now = m_lead_speeds.back().first;
    double sum = 0;
    int n = 0;
    for (const auto& [t, v] : m_lead_speeds)
      if (now - t <= window) {
        sum += v;
        ++n;
      }
    return n ? sum / n : 0;
  }

  void updateMetrics() {
    m_track_error = m_tail.trackError(m_os.x, m_os.y);
    if (m_tail.empty()) {
      m_alignment = 0;
      return;
    }
    const double tail_ang = m_tail.tailAngle(m_os.x, m_os.y);
    m_mark_bng = std::fabs(angle180(relativeBearing(m_os, m_tail.aft().x, m_tail.aft().y)));
    m_alignment = tail_ang + m_mark_bng;
  }

  std::string recap() const {
    std::string r = "convoy_rng=" + num(m_convoy_range, 1) + ",vname=" + tolower(m_contact) +
                    ",rng_delta=" + num(m_convoy_range - m_active.idealRange(), 1) +
                    ",tail_cnt=" + uintToString(m_tail.markers().size()) +
                    ",cmode=" + convoyModeName(m_mode);
    if (!m_tail.empty()) {
      r += ",tail_rng=" + num(m_tail.tailRange(m_os.x, m_os.y), 1) +
           ",tail_ang=" + num(m_tail.tailAngle(m_os.x, m_os.y)) + ",mark_bng=" + num(m_mark_bng) +
           ",almnt=" + num(m_alignment);
    }
    r += ",set_spd=" + num(m_set_speed, 3) + ",cnv_avg2=" + num(leadAverage(2), 3) +
         ",cnv_avg5=" + num(leadAverage(5), 3);
    if (!m_tail.empty())
      r += ",mx=" + num(m_tail.aft().x, 1) + ",my=" + num(m_tail.aft().y, 1) +
           ",mid=" + uintToString(m_tail.aft().id);
    return r;
  }

  void postPolicy() {
    if (m_policy_posted && m_last_compression == m_compression) return;
    m_policy_posted = true;
    m_last_compression = m_compression;
    postMessage(
        "CONVOY_SPD_POLICY",
        "full_stop_rng=" + num(m_active.full_stop) + ",vname=" + m_us_name +
            ",slower_rng=" + num(m_active.slower) + ",ideal_rng=" + num(m_active.idealRange()) +
            ",faster_rng=" + num(m_active.faster) + ",full_lag_rng=" + num(m_active.full_lag) +
            ",lag_spd_delta=" + num(m_active.lag_speed_delta) + ",max_compress=0.9");
    postMessage("CONVOY_STAT_RECAP", "follower=" + m_us_name + ",leader=" + tolower(m_contact) +
                                         ",ideal_rng=" + num(m_active.idealRange()) +
                                         ",compression=" + num(m_compression) + ",index=0");
  }

  std::string markerLabel(const ConvoyMarker& m) const {
    return m_us_name + "_" + tolower(m_contact) + "_" + uintToString(m.id);
  }

  void postMarker(const ConvoyMarker& m, bool aft) {
    XYPoint p(m.x, m.y);
    p.set_label(markerLabel(m));
    p.set_vertex_color(aft ? "white" : m_marker_color);
    if (m_marker_label_color != "off") p.set_label_color(m_marker_label_color);
    p.set_vertex_size(m_marker_size);
    postMessage("VIEW_POINT", p.get_spec(2));
  }

  void eraseMarker(const ConvoyMarker& m) {
    XYPoint p(m.x, m.y);
    p.set_active(false);
    p.set_label(markerLabel(m));
    postMessage("VIEW_POINT", p.get_spec(2));
  }

  ConvoyTail m_tail;
  ConvoyPolicy m_policy, m_good_policy, m_active;
  double m_compression = 0;
  double m_last_compression = -1;
  bool m_recap_verbose = false;
  bool m_configured = false;
  bool m_policy_posted = false;
  std::vector<VarDataPair> m_convoy_flags, m_marker_flags;
  std::string m_marker_color = "blue";
  std::string m_marker_label_color = "off";
  double m_marker_size = 4;

  std::deque<std::pair<double, double>> m_lead_speeds;  // local time, speed
  double m_convoy_range = 0;
  ConvoyMode m_mode = ConvoyMode::Close;
  double m_set_speed = 0;
  double m_track_error = 0;
  double m_mark_bng = 0;
  double m_alignment = 0;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_ConvoyV21(domain);
}
