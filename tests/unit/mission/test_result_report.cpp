#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ResultReport.h"

BOOST_AUTO_TEST_CASE(joins_columns_by_format) {
  const std::vector<std::string> cols{"result=pass", "odometry=1451"};
  BOOST_TEST(makeReportLine(cols, ReportLineFormat::Csp) == "result=pass, odometry=1451");
  BOOST_TEST(makeReportLine(cols, ReportLineFormat::White) == "result=pass odometry=1451");
  BOOST_TEST(makeReportLine({}, ReportLineFormat::White) == "");
}

BOOST_AUTO_TEST_CASE(parses_line_format) {
  ReportLineFormat f = ReportLineFormat::White;
  BOOST_TEST(parseReportLineFormat(" CSP ", f));
  BOOST_TEST((f == ReportLineFormat::Csp));
  BOOST_TEST(parseReportLineFormat("white", f));
  BOOST_TEST((f == ReportLineFormat::White));
  BOOST_TEST(!parseReportLineFormat("tabs", f));
  BOOST_TEST((f == ReportLineFormat::White));
}

BOOST_AUTO_TEST_CASE(appends_lines_and_reports_unwritable_files) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("result_report_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "results.txt").string();
  std::string why;
  BOOST_TEST(appendReportLine(path, "grade=pass", why));
  BOOST_TEST(appendReportLine(path, "grade=fail", why));
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  BOOST_TEST(text.str() == "grade=pass\ngrade=fail\n");
  BOOST_TEST(!appendReportLine((dir / "no/such/dir/r.txt").string(), "x", why));
  BOOST_TEST(why.find("cannot write") != std::string::npos);
  fs::remove_all(dir);
}
