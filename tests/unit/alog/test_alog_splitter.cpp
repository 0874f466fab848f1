#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "AlogReader.h"
#include "AlogSplitter.h"
#include "AlogTestFiles.h"

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

BOOST_AUTO_TEST_CASE(one_file_per_variable_with_few_open_files) {
  const std::string log = std::string(kSmallLog) +
                          "5.0 BHV_IPF pHelmIvP:9:waypt_survey ipf \n"
                          "6.0 REPORT src x=1,y=2,z=3 \n";
  TempFile in(log);
  SplitOptions o;
  o.dir = in.str() + "_split";
  o.max_open_files = 2;
  BOOST_REQUIRE(addDetachedSpec("REPORT:x:z", o));
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  AlogSplitter splitter(o);
  std::string error;
  BOOST_REQUIRE_MESSAGE(splitter.run(reader, error), error);
  const std::string nav = readAll(fs::path(o.dir) / "NAV_X.klog");
  BOOST_TEST(nav.find("%% LOGSTART") != std::string::npos);
  BOOST_TEST(std::count(nav.begin(), nav.end(), '\n') == 5 + 3);
  BOOST_TEST(fs::exists(fs::path(o.dir) / "BHV_IPF_waypt_survey.klog"));
  BOOST_TEST(readAll(fs::path(o.dir) / "REPORT:x.klog").find(" 1 \n") != std::string::npos);
  BOOST_TEST(!fs::exists(fs::path(o.dir) / "REPORT:y.klog"));
  BOOST_TEST(fs::exists(fs::path(o.dir) / "REPORT:z.klog"));
  BOOST_TEST(readAll(fs::path(o.dir) / "summary.klog").find("var=NAV_X,lines=3") !=
             std::string::npos);
  fs::remove_all(o.dir);
}

BOOST_AUTO_TEST_CASE(default_directory_name) {
  BOOST_TEST(defaultSplitDir("logs/alpha.alog") == "logs/alpha_alvtmp");
}
