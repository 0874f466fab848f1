// What the tests of the more behaviors share: a plugin helm that must configure cleanly,
// and one behavior of a type built on its own, run once on a given buffer, for a look at
// the function it hands the helm.
#pragma once

#include <boost/test/unit_test.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "InfoBuffer.h"
#include "IvPFunction.h"
#include "PluginHelm.h"

struct CleanHelm : PluginHelm {
  CleanHelm(const std::string& bhv, const IvPDomain& domain) : PluginHelm(bhv, domain) {
    for (const auto& p : problems()) BOOST_ERROR(p);
  }
  explicit CleanHelm(const std::string& bhv) : CleanHelm(bhv, courseSpeedDomain()) {}
};

using Params = std::vector<std::pair<std::string, std::string>>;

// A fresh behavior of `type` configured with `params` over `domain`, outside any helm,
// reading `buffer`, for a look at the functions it hands the helm. Its plugin stays loaded
// as long as this object lives.
struct LoneBehavior {
  LoneBehavior(const std::string& type, const IvPDomain& domain, const Params& params)
      : helm("", domain), created(helm.registry().create(type, domain)) {
    BOOST_REQUIRE_MESSAGE(created.behavior, created.error);
    for (const auto& [param, value] : params)
      BOOST_REQUIRE_MESSAGE(created.behavior->applyParam(param, value), param << " = " << value);
    created.behavior->setInfoBuffer(&buffer);
  }
  // One running iteration at time `t`: the function produced (null for none).
  std::unique_ptr<IvPFunction> run(double t = 1) {
    buffer.setCurrTime(t);
    return std::unique_ptr<IvPFunction>(created.behavior->onRunState());
  }

  PluginHelm helm;
  CreatedBehavior created;
  InfoBuffer buffer;
};
