// A MOOSDB of a named community on a free port, and a mission file for the apps that join
// it: ServerHost and ServerPort of that DB, Community, TERM_REPORTING = false, then the
// given ProcessConfig blocks. Apps started with path() find the DB as they would in a
// mission. The file is removed at the end.
//
//   moos::test::CommunityMission m("alpha", "ProcessConfig = uProcessWatch\n{\n}\n");
//   moos::test::TestProcess watch("uProcessWatch", {m.path()});
#pragma once

#include <string>

#include "MOOSDBProcess.h"

namespace moos::test {

class CommunityMission {
 public:
  CommunityMission(const std::string& community, const std::string& blocks);
  ~CommunityMission();
  CommunityMission(const CommunityMission&) = delete;
  CommunityMission& operator=(const CommunityMission&) = delete;

  MOOSDBProcess& db() { return db_; }
  int port() const { return db_.port(); }
  const std::string& path() const { return path_; }

 private:
  MOOSDBProcess db_;
  std::string path_;
};

}  // namespace moos::test
