// One post an uField engine asks its app to make. The engines are free of MOOS so they are
// unit-tested directly; the apps hand each Posting to Notify().
#pragma once

#include <string>
#include <vector>

struct Posting {
  std::string var;
  std::string sval;
  double dval = 0;
  bool is_double = false;
  std::string aux;  // source auxiliary ("" = none)

  static Posting text(std::string var, std::string value, std::string aux = "") {
    return {std::move(var), std::move(value), 0, false, std::move(aux)};
  }
  static Posting number(std::string var, double value, std::string aux = "") {
    return {std::move(var), "", value, true, std::move(aux)};
  }
};

using Postings = std::vector<Posting>;
