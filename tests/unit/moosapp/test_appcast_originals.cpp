// Our appcast codec against what the original MOOS-IvP 24.8 posted: the captured APPCAST
// values in ../shared/spec/original-samples and every APPCAST line in the fixture logs
// (../shared/fixtures/logs, plain and gzipped) parse and serialise back byte for byte, and
// an appcasting app of ours with a like report posts exactly the original's string.
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "AppCast.h"
#include "AppCastingMOOSApp.h"
#include "InProcessComms.h"
#include "MBUtils.h"

namespace fs = std::filesystem;

namespace {

fs::path shared() {
  const char* dir = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE_MESSAGE(dir, "MOOSIVP_SHARED is not set");
  return dir;
}

// A sample file holds one value and a newline.
std::string sample(const std::string& name) {
  std::ifstream in(shared() / "spec/original-samples" / name, std::ios::binary);
  BOOST_REQUIRE_MESSAGE(in, name);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// The APPCAST values of one .alog or .alog.gz: a line is "time var source value " (the
// logger adds one blank), and an appcast value starts with "proc=".
std::vector<std::string> appcastsIn(const fs::path& file) {
  std::ifstream raw(file, std::ios::binary);
  boost::iostreams::filtering_istream in;
  if (file.extension() == ".gz") in.push(boost::iostreams::gzip_decompressor());
  in.push(raw);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream cols(line);
    std::string time, var;
    if (!(cols >> time >> var) || var != "APPCAST") continue;
    size_t start = line.find("proc=");
    if (start == std::string::npos) continue;
    std::string value = line.substr(start);
    if (!value.empty() && value.back() == ' ') value.pop_back();
    out.push_back(value);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(captured_samples_round_trip) {
  for (const char* name : {"pHelmIvP.txt", "uSimMarineV22.txt", "pMarinePIDV22.txt",
                           "pNodeReporter.txt", "uProcessWatch.txt"}) {
    const std::string original = sample(name);
    auto ac = AppCast::fromString(original);
    BOOST_REQUIRE_MESSAGE(ac, name);
    BOOST_TEST(ac->serialize() == original, name);
    BOOST_TEST(ac->getNodeName() == "alpha");
  }
}

BOOST_AUTO_TEST_CASE(sample_fields_read_as_the_original_meant_them) {
  auto helm = AppCast::fromString(sample("pHelmIvP.txt"));
  BOOST_REQUIRE(helm);
  BOOST_TEST(helm->getProcName() == "pHelmIvP");
  BOOST_TEST(helm->getIteration() == 1673u);
  BOOST_TEST(helm->getMessages().rfind("  Comms Policy: open\n  Helm Iteration:  1535\n", 0) == 0);
  BOOST_TEST(helm->getMessages().find("\n!@") == std::string::npos);
  BOOST_REQUIRE_EQUAL(helm->getEvents().size(), 1u);
  BOOST_TEST((helm->getEvents()[0].time == 35.03));
  BOOST_TEST(helm->getEvents()[0].text == "var=MOOS_MANUAL_OVERRIDE:matter=true, skew=0.12");
  BOOST_TEST(helm->getRunWarningCount() == 0u);

  // Events come oldest first; those the original stamped before its clock started have
  // no time, and the viewer shows the newest first.
  auto watch = AppCast::fromString(sample("uProcessWatch.txt"));
  BOOST_REQUIRE(watch);
  BOOST_REQUIRE_EQUAL(watch->getEvents().size(), 6u);
  BOOST_TEST(watch->getEventCount() == 6u);
  BOOST_TEST(watch->getEvents()[0].text == "Noted to be present: [capture]");
  BOOST_TEST((watch->getEvents()[0].time == 33.94));
  BOOST_TEST(!watch->getEvents()[5].time);
  BOOST_TEST(watch->getEvents()[5].text == "Noted to be present: [pNodeReporter]");
  const std::string text = watch->getFormattedString();
  BOOST_TEST(text.find("Most Recent Events (6):\n") != std::string::npos);
  BOOST_TEST(text.find("\n[33.94]: Noted to be present: [capture]\nNoted to be present: "
                       "[pLogger]\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(every_fixture_log_appcast_round_trips) {
  size_t values = 0, with_warnings = 0, with_events = 0;
  for (const auto& entry : fs::recursive_directory_iterator(shared() / "fixtures/logs")) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !(name.ends_with(".alog") || name.ends_with(".alog.gz")))
      continue;
    if (entry.path().string().find("/tools/") != std::string::npos) continue;  // tool outputs
    for (const std::string& original : appcastsIn(entry.path())) {
      ++values;
      auto ac = AppCast::fromString(original);
      BOOST_REQUIRE_MESSAGE(ac, name << ": " << original.substr(0, 80));
      BOOST_TEST(ac->serialize() == original, name << ": " << original.substr(0, 80));
      with_warnings += ac->getRunWarningCount() > 0;
      with_events += !ac->getEvents().empty();
    }
  }
  BOOST_TEST(values >= 200u);
  BOOST_TEST(with_warnings > 0u);
  BOOST_TEST(with_events > 0u);
}

// The original keeps run warnings in text order ("Set..." before "The..." before "p...").
BOOST_AUTO_TEST_CASE(run_warnings_in_the_originals_order) {
  size_t seen = 0;
  for (const auto& entry : fs::recursive_directory_iterator(shared() / "fixtures/logs"))
    if (entry.path().filename().string().ends_with(".alog.gz"))
      for (const std::string& original : appcastsIn(entry.path()))
        if (auto ac = AppCast::fromString(original); ac && ac->getRunWarningCount() == 3) {
          auto warnings = ac->getRunWarnings();
          BOOST_REQUIRE_EQUAL(warnings.size(), 3u);
          BOOST_TEST(warnings[0].text ==
                     "Set deprecated_ok = true to silence deprecation warning.");
          BOOST_TEST(warnings[2].text.ends_with(" is deprecated."));
          BOOST_TEST(ac->getFormattedString().find("Runtime Warnings: 3\n[1]: Set deprecated_ok") !=
                     std::string::npos);
          ++seen;
        }
  BOOST_TEST(seen > 0u);
}

namespace {

// An app of ours whose report is the original app's report, line for line.
class LikeApp : public AppCastingMOOSApp {
 public:
  LikeApp(std::string report, unsigned iteration) : report_(std::move(report)) {
    m_iteration = iteration - 1;  // the next Iterate() is the captured iteration
  }

 protected:
  bool Iterate() override {
    AppCastingMOOSApp::Iterate();
    AppCastingMOOSApp::PostReport();
    return true;
  }
  bool buildReport() override {
    m_msgs << report_;
    return true;
  }

 private:
  std::string report_;
};

}  // namespace

BOOST_AUTO_TEST_CASE(our_framework_posts_the_originals_string) {
  for (const char* name : {"uSimMarineV22.txt", "pMarinePIDV22.txt", "pNodeReporter.txt"}) {
    const std::string original = sample(name);
    auto cast = AppCast::fromString(original);
    BOOST_REQUIRE(cast);
    LikeApp app(cast->getMessages(), cast->getIteration());
    InProcessComms comms(cast->getProcName(), "alpha");
    const std::string mission =
        "Community = alpha\nTERM_REPORTING = false\nProcessConfig = " + cast->getProcName() +
        "\n{\n  AppTick = 4\n}\n";
    BOOST_REQUIRE(
        app.StartUp(cast->getProcName(), MissionFile::fromString(mission, "a.moos"), comms));
    comms.Connect();
    app.Step();  // the first appcast is published unasked
    auto posted = comms.PostedTo("APPCAST");
    BOOST_REQUIRE_EQUAL(posted.size(), 1u);
    BOOST_TEST(posted[0].GetString() == original, name);
  }
}
