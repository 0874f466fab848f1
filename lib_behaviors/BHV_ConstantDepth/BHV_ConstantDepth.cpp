// Prefers one depth (guide ch. 29).
#include "ConstantValueBehavior.h"

namespace {

class BHV_ConstantDepth : public ConstantValueBehavior {
 public:
  explicit BHV_ConstantDepth(IvPDomain domain)
      : ConstantValueBehavior(
            domain, ConstantValueSpec{"depth", "depth", "NAV_DEPTH", "depth_mismatch_var", 3, 100,
                                      50, false, true}) {
    IvPBehavior::setParam("name", "const_depth");
  }
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_ConstantDepth(domain);
}
