// Every pMarineViewer block of the original's missions (../shared/fixtures/missions/*/*.moos)
// is accepted unchanged: no configuration warning. The meta_*.moos files are nsplug
// templates: they are expanded first, with the macros their launch scripts pass.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "InProcessComms.h"
#include "MarineViewer.h"
#include "MissionPreprocessor.h"

namespace fs = std::filesystem;

namespace {

std::optional<MissionFile> loadMission(const fs::path& path, std::string& error) {
  if (!path.filename().string().starts_with("meta_"))
    return MissionFile::load(path.string(), error);
  MacroTable macros;
  for (auto [k, v] : {std::pair{"WARP", "10"},
                      {"IP_ADDR", "localhost"},
                      {"MOOS_PORT", "9000"},
                      {"PSHARE_PORT", "9200"},
                      {"LAUNCH_GUI", "yes"},
                      {"VNAMES", "abe:ben"},
                      {"POINTS", "0,0"},
                      {"VNAME", "abe"},
                      {"START_POS", "0,0"}})
    macros.define(k, v);
  std::ostringstream log;
  NsplugMessages messages(log, path.string(), "targ");
  PreprocessorOptions options;
  options.search_path = {path.parent_path().string()};
  PreprocessResult r =
      MissionPreprocessor(options, macros, messages).run(path.string(), path.string());
  if (!r.ok) {
    error = log.str();
    return std::nullopt;
  }
  return MissionFile::fromString(r.text, path.string());
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_fixture_viewer_block_is_accepted_without_warnings) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  int blocks = 0;
  for (const auto& dir : fs::directory_iterator(fs::path(shared) / "fixtures" / "missions")) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".moos") continue;
      std::string error;
      auto mission = loadMission(f.path(), error);
      BOOST_REQUIRE_MESSAGE(mission, error);
      if (mission->block("pMarineViewer").empty()) continue;
      ++blocks;
      InProcessComms comms("pMarineViewer", "shoreside");
      MarineViewer app;
      // The blocks name no http_port; the test must not take 9080 from a running viewer.
      app.SetCommandLine(AppCommandLine::parse({"pMarineViewer", "--http_port=0"}));
      BOOST_REQUIRE(app.StartUp("pMarineViewer", *mission, comms));
      std::string text;
      for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
      BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, f.path().string() << ":\n"
                                                                                   << text);
    }
  }
  BOOST_TEST(blocks >= 8);
}
