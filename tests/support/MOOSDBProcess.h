// A MOOSDB of our own on a free loopback port, for tests that need a live server:
//
//   moos::test::MOOSDBProcess db;                    // MOOSDB --moos_port=0, waits for it
//   moos::test::MOOSDBProcess db({"--moos_time_warp=10"}, "Community = x\n");
//   connect to db.port(); db.process().output() has its log.
//
// The kernel picks the port (--moos_port=0) and the DB prints it, so parallel tests never
// collide. The mission file given as text is written to a temporary file and passed as the
// first argument; without one the DB runs on defaults. Throws std::runtime_error if the DB
// does not report listening within 10 s.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "TestProcess.h"

namespace moos::test {

class MOOSDBProcess {
 public:
  explicit MOOSDBProcess(const std::vector<std::string>& extra_args = {},
                         const std::string& mission_text = "");
  ~MOOSDBProcess();

  int port() const { return port_; }
  TestProcess& process() { return *process_; }
  // The mission file path ("" when none was given); other programs of the test may use it.
  const std::string& missionPath() const { return mission_path_; }

 private:
  std::string mission_path_;
  std::unique_ptr<TestProcess> process_;
  int port_ = 0;
};

// Writes `text` to a new temporary file ending in `suffix` and returns its path; the caller
// removes it (MOOSDBProcess does for its mission file).
std::string writeTempFile(const std::string& text, const std::string& suffix);

// Waits until the DB's DB_RWSUMMARY shows `app` subscribed to `var`, so that what is posted
// next reaches it (an app's registration and its first posts race a test's own posts).
bool waitSubscribed(const MOOSDBProcess& db, const std::string& app, const std::string& var,
                    double timeout_s);

}  // namespace moos::test
