// IVPHELM_SUMMARY as the original helm writes it: comma-separated key=value fields, the first
// post complete and later ones journal style (guide §5.6, §47.6).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "HelmStatus.h"

class HelmSummary {
 public:
  // Every field of the summary of `status`, in the original's order. A key may repeat
  // (one var= per domain variable).
  static std::vector<std::pair<std::string, std::string>> fields(const HelmStatus& status);

  // The post for this iteration: iter and utc_time, then each field whose text changed
  // since the previous post (the var= fields count as one). Complete the first time and
  // after requestFull() (IVPHELM_REJOURNAL).
  std::string journal(const HelmStatus& status);
  void requestFull() { m_last.clear(); }

 private:
  std::map<std::string, std::string> m_last;  // key -> its fields' text
};
