// The processes uXMS knows of (users guide 53.3.3): every client named in DB_CLIENTS, with
// a one-character ID for selecting it, when it was last listed, when mail from it last
// arrived, and whether the user included or excluded it.
#pragma once

#include <optional>
#include <string>
#include <vector>

class ProcessTable {
 public:
  enum class Mark { None, Included, Excluded };
  struct Process {
    char id = '?';
    std::string name;
    double listed_time = -1;  // last DB_CLIENTS naming it (MOOS time)
    double mail_time = -1;    // last mail written by it; -1 if none
    Mark mark = Mark::None;
  };

  // A DB_CLIENTS value ("a,b,c,") received at `time`. New names get the next free ID.
  void onClients(const std::string& clients, double time);
  void onMail(const std::string& source, double time);

  const std::vector<Process>& processes() const { return procs_; }
  // The process with this ID, if any.
  const Process* byId(char id) const;
  void setMark(const std::string& name, Mark mark);
  bool isExcluded(const std::string& name) const;
  std::vector<std::string> included() const;
  void clearMarks();

 private:
  Process* find(const std::string& name);
  char nextId() const;
  std::vector<Process> procs_;
};
