// uPokeDB (users guide ch. 56): once connected, reads the poked variables' state from the
// DB, posts the pokes, reads the state again, prints the PRIOR and AFTER tables on stdout
// and quits. The DB's ALL answer gives both tables, so they show the DB's own view (its
// time since start, the last writer, and no change where a type mismatch refused a poke).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "CMOOSApp.h"
#include "PokeRequest.h"

class PokeDB : public CMOOSApp {
 public:
  explicit PokeDB(std::vector<PokeRequest> pokes);

  // True once the pokes were made and reported.
  bool Done() const { return done_; }
  // True if the DB never answered; the pokes may or may not have been made.
  bool Failed() const { return failed_; }

  void PrintHelp(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool Iterate() override;

 private:
  std::vector<std::string> PokedVariables() const;
  std::vector<PokeRequest> pokes_;
  bool done_ = false;
  bool failed_ = false;
  int attempts_ = 0;
  double started_real_ = 0;
  bool said_waiting_ = false;
};
