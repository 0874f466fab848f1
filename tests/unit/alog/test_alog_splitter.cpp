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
                          "5.5 VIEW_POINT pHelmIvP:9:waypt_survey x=1,y=2 \n"
                          "5.6 VIEW_SEGLIST pHelmIvP:9:waypt_survey pts={1,2} \n"
                          "6.0 REPORT src X=1,y=2,z=3 \n";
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
  // The lines as logged, no header (the original's .klog files).
  BOOST_TEST(readAll(fs::path(o.dir) / "NAV_X.klog") ==
             "1.00000         NAV_X                uSimMarineV22   1.00000      \n"
             "3.00000         NAV_X                uSimMarineV22   2.00000      \n"
             "3.00000         NAV_X                uSimMarineV22   2.00000      \n");
  // An entry before the log's start is left out.
  BOOST_TEST(!fs::exists(fs::path(o.dir) / "DB_TIME.klog"));
  BOOST_TEST(fs::exists(fs::path(o.dir) / "BHV_IPF_waypt_survey.klog"));
  // Every VIEW_* drawing goes to VISUALS.klog.
  BOOST_TEST(readAll(fs::path(o.dir) / "VISUALS.klog").find("VIEW_SEGLIST") != std::string::npos);
  BOOST_TEST(!fs::exists(fs::path(o.dir) / "VIEW_POINT.klog"));
  // A detached field (keys read in lower case): time, VAR:key, source and value.
  BOOST_TEST(readAll(fs::path(o.dir) / "REPORT:x.klog") == "6.0  REPORT:x  src  1\n");
  BOOST_TEST(!fs::exists(fs::path(o.dir) / "REPORT:y.klog"));
  BOOST_TEST(fs::exists(fs::path(o.dir) / "REPORT:z.klog"));
  BOOST_TEST(readAll(fs::path(o.dir) / "summary.klog").find("var=NAV_X,lines=3") !=
             std::string::npos);
  fs::remove_all(o.dir);
}

BOOST_AUTO_TEST_CASE(default_directory_name) {
  BOOST_TEST(defaultSplitDir("logs/alpha.alog") == "logs/alpha_alvtmp");
  BOOST_TEST(defaultSplitDir("logs/alpha.alog.gz") == "logs/alpha_alvtmp");
}
