// Prefers one speed (guide ch. 31).
#include "ConstantValueBehavior.h"

namespace {

class BHV_ConstantSpeed : public ConstantValueBehavior {
 public:
  explicit BHV_ConstantSpeed(IvPDomain domain)
      : ConstantValueBehavior(domain, ConstantValueSpec{"speed", "speed", "NAV_SPEED",
                                                        "speed_mismatch_var", 0, 0.2, 0, false}) {
    IvPBehavior::setParam("name", "const_spd");
  }
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_ConstantSpeed(domain);
}
