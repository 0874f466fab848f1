// The viewers' browser cases run only where Debian's `chromium` is installed; elsewhere
// Boost.Test skips them and says why:
//
//   BOOST_AUTO_TEST_SUITE(browser, *boost::unit_test::precondition(moos::test::NeedsChromium()))
#pragma once

#include <boost/test/unit_test.hpp>

#include "HeadlessBrowser.h"

namespace moos::test {

struct NeedsChromium {
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const {
    boost::test_tools::assertion_result r(HeadlessBrowser::available());
    r.message() << "chromium is not installed (scripts/setup.sh installs it)";
    return r;
  }
};

}  // namespace moos::test
