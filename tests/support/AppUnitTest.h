// For unit tests of AppCastingMOOSApp subclasses driven through InProcessComms: a mission
// text holding one app block, the app's appcast as a user sees it (empty if the app declines
// to build one), the values it posted to a variable, and (TextContains.h) a substring test
// that reads well in BOOST_TEST(contains(t, "..."), t).
#pragma once

#include <string>
#include <vector>

#include "InProcessComms.h"
#include "TextContains.h"

namespace moos::test {

// No terminal reports, community alpha, `globals` lines, then `ProcessConfig = app { block }`.
inline std::string blockMission(const std::string& app, const std::string& block,
                                const std::string& globals = "") {
  return "TERM_REPORTING = false\nCommunity = alpha\n" + globals + "ProcessConfig = " + app +
         "\n{\n" + block + "}\n";
}

template <class App>
std::string appcastText(App& app) {
  auto cast = app.MakeAppCast();
  return cast ? cast->getFormattedString() : "";
}

// The app's configuration warnings, one per line ("" when there are none).
template <class App>
std::string configWarningText(const App& app) {
  std::string text;
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
  return text;
}

// What the app posted to `var`, oldest first, each value as text.
inline std::vector<std::string> postedValues(const InProcessComms& comms, const std::string& var) {
  std::vector<std::string> out;
  for (const CMOOSMsg& m : comms.PostedTo(var)) out.push_back(m.GetAsString());
  return out;
}

}  // namespace moos::test
