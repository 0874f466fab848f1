// uMemWatch (not in the guide; its parameters and posts are inferred from the original's
// missions and logs, docs/umemwatch.md): MemWatch (src/memwatch) fed with DB_CLIENTS and
// the apps' <APP>_PID, sampling /proc/<pid>/status into <APP>_MEM (kB).
#pragma once

#include "AppCastingMOOSApp.h"
#include "MemWatch.h"

class UMemWatch : public AppCastingMOOSApp {
 public:
  // The reader is /proc/<pid>/status unless a test gives another.
  explicit UMemWatch(MemWatch::Reader reader = procStatusReader);
  static ProcessMemory procStatusReader(long pid);

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  MemWatch m_watch;
  double m_gap = 1;
  std::vector<std::string> m_pid_vars;  // registered, restored after a reconnect
};
