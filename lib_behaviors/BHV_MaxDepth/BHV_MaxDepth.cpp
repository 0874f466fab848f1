// Keeps the vehicle above a maximum depth (guide ch. 32): a depth objective function that
// tempers deeper preferences of other behaviors, rather than an error as in OpRegion.
#include <optional>

#include "BuildUtils.h"
#include "DepthLimitFunction.h"
#include "IvPBehavior.h"
#include "MBUtils.h"

namespace {

class BHV_MaxDepth : public IvPBehavior {
 public:
  explicit BHV_MaxDepth(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "maxdepth");
    m_domain = subDomain(m_domain, "depth");
    addInfoVars("NAV_DEPTH");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "max_depth") {
      double depth = 0;
      if (!setNonNegDoubleOnString(depth, value)) return refuse("a non-negative depth in meters");
      m_max_depth = depth;
      return true;
    }
    // The guide names tolerance an alias of basewidth (ch. 32.3).
    if (param == "basewidth" || param == "tolerance")
      return setNonNegDoubleOnString(m_basewidth, value) ||
             refuse("a non-negative width in meters");
    if (param == "depth_slack_var")
      return setNonWhiteVarOnString(m_depth_slack_var, value) ||
             refuse("a MOOS variable name without white space");
    return false;
  }

  IvPFunction* onRunState() override {
    // The guide gives no default limit; guessing one could let a vehicle dive too deep.
    if (!m_max_depth) {
      postEMessage("BHV_MaxDepth " + m_descriptor +
                   ": max_depth is not set (expected max_depth = <meters>)");
      return nullptr;
    }
    if (!m_depth_slack_var.empty()) {
      bool ok = false;
      const double depth = getBufferDoubleVal("NAV_DEPTH", ok);
      if (ok) postMessage(m_depth_slack_var, *m_max_depth - depth);
    }
    std::string warnings;
    IvPFunction* ipf = buildDepthLimitFunction(m_domain, *m_max_depth, m_basewidth, warnings);
    if (!ipf) postWMessage("BHV_MaxDepth " + m_descriptor + ": " + warnings);
    return ipf;
  }

 private:
  bool refuse(const std::string& expected) {
    setParamError("expected " + expected);
    return false;
  }

  std::optional<double> m_max_depth;
  double m_basewidth = 100;  // guide ch. 32.3
  std::string m_depth_slack_var;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_MaxDepth(domain);
}
