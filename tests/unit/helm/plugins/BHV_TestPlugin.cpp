// A behavior built as its own library, the way third-party behaviors are: it wants speed
// `speed` and throws from onRunState when configured with `throw = true`.
#include <stdexcept>

#include "IvPBehavior.h"
#include "MBUtils.h"

class BHV_TestPlugin : public IvPBehavior {
 public:
  explicit BHV_TestPlugin(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "test_plugin");
  }
  bool setParam(std::string param, std::string value) override {
    param = tolower(param);
    if (param == "speed") return setDoubleOnString(m_speed, value);
    if (param == "throw") return setBooleanOnString(m_throw, value);
    return false;
  }
  IvPFunction* onRunState() override {
    if (m_throw) throw std::runtime_error("plugin failure");
    const int i = m_domain.getIndex("speed");
    if (i < 0) return nullptr;
    IvPDomain sub;
    const auto u = static_cast<unsigned int>(i);
    sub.addDomain("speed", m_domain.getVarLow(u), m_domain.getVarHigh(u), m_domain.getVarPoints(u));
    PDMap* map = new PDMap(sub);
    const int target = static_cast<int>(sub.getDiscreteVal(0, m_speed));
    for (unsigned int k = 0; k < sub.getVarPoints(0); ++k) {
      IvPBox box(1);
      box.setPTS(0, static_cast<int>(k), static_cast<int>(k));
      box.setWTS({0.0, static_cast<int>(k) == target ? 100.0 : 0.0});
      map->addBox(box);
    }
    return new IvPFunction(map);
  }

 private:
  double m_speed = 0;
  bool m_throw = false;
};

extern "C" {
IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_TestPlugin(domain);
}
}
