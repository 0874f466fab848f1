// What the uField engine tests read out of a Postings list.
#pragma once

#include <string>
#include <vector>

#include "Posting.h"

// The string values posted to `var`, in order.
inline std::vector<std::string> valuesOf(const Postings& posts, const std::string& var) {
  std::vector<std::string> v;
  for (const Posting& p : posts)
    if (p.var == var) v.push_back(p.sval);
  return v;
}

inline size_t countOf(const Postings& posts, const std::string& var) {
  return valuesOf(posts, var).size();
}

inline std::vector<std::string> varsOf(const Postings& posts) {
  std::vector<std::string> v;
  for (const Posting& p : posts) v.push_back(p.var);
  return v;
}
