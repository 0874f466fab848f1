// A substring test that reads well in an assertion and shows the text when it fails:
//   BOOST_TEST(contains(report, "Total AppCasts: 3"), report);
#pragma once

#include <string>

namespace moos::test {

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace moos::test
