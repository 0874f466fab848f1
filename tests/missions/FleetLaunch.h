// A fixture fleet mission (several communities, fixed ports) launched by its own
// `launch.sh --nogui --xlaunched WARP` in a network namespace of the test's own, with our
// programs first on PATH, and driven as the original's reference runs were: pokes through
// uPokeDB on a community's targ_ file, conditions polled on the growing .alog files, and
// ktm to stop the run on every way out.
#pragma once

#include <boost/test/unit_test.hpp>
#include <functional>
#include <string>
#include <vector>

#include "MissionHarness.h"
#include "NetNamespace.h"

namespace mission_test {

struct FleetLaunch {
  // Copies the fixture (without the Run lines of `left_out`), lets `edit` change the copy in
  // its folder, then launches it; the test fails unless launch.sh returns 0.
  FleetLaunch(const std::string& mission, const std::string& warp,
              const std::vector<std::string>& left_out,
              const std::function<void(const std::string& dir)>& edit);
  ~FleetLaunch();  // stop()
  FleetLaunch(const FleetLaunch&) = delete;
  FleetLaunch& operator=(const FleetLaunch&) = delete;

  // ktm on the mission folder (once): every pAntler stops its apps, pLogger closes its log.
  void stop();
  // uPokeDB targ_<community>.moos with `pairs` ("VAR=value ...").
  void poke(const std::string& community, const std::string& pairs);
  // The community's .alog, found by its folder's prefix (LOG_ABE, XLOG_SHORESIDE); "" until
  // pLogger has made it.
  std::string alog(const std::string& prefix) const;
  // Polls that log until `done` holds for its entries of `vars`, or time runs out.
  bool waitForLog(const std::string& prefix, const std::vector<std::string>& vars,
                  const std::function<bool(const std::vector<LogEntry>&)>& done,
                  double timeout_s) const;
  // Whether the community's helm reached IVPHELM_STATE `state` (PARK, DRIVE) in time.
  bool helmState(const std::string& prefix, const std::string& state, double timeout_s) const;

  TempDir dir;
  moos::test::NetNamespace ns;

 private:
  // `command` in a shell in the mission folder inside the namespace, our programs on PATH.
  std::vector<std::string> inNamespace(const std::string& command) const;
  bool stopped_ = false;
};

// A test precondition: the fleet's fixed ports need a namespace of their own, which needs
// root; the message says why not.
boost::test_tools::assertion_result namespacesAvailable(boost::unit_test::test_unit_id);

// The LOGSTART of an .alog (its entries' times count from it), so logs of different
// communities can be put on one clock.
double logStart(const std::string& alog);

}  // namespace mission_test
