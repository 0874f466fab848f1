#include <sys/stat.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "LogFolder.h"
#include "LoggerTestDir.h"

BOOST_AUTO_TEST_CASE(folder_path_joins_with_one_slash) {
  BOOST_TEST(logFolderPath("./", "R") == "./R");
  BOOST_TEST(logFolderPath("/data/logs//", "R") == "/data/logs/R");
  BOOST_TEST(logFolderPath("", "R") == "./R");
  BOOST_TEST(logFolderPath("/", "R") == "/R");
}

BOOST_AUTO_TEST_CASE(creates_the_folder_and_accepts_an_existing_one) {
  LoggerTestDir dir;
  std::string error;
  bool fell_back = true;
  auto path = createLogFolder(dir.str() + "/", "LOG_X", error, fell_back);
  BOOST_REQUIRE(path);
  BOOST_TEST(*path == dir.str() + "/LOG_X");
  BOOST_TEST(!fell_back);
  struct stat st {};
  BOOST_REQUIRE(::stat(path->c_str(), &st) == 0);
  BOOST_TEST((st.st_mode & 0777) == 0755u);
  BOOST_TEST(createLogFolder(dir.str(), "LOG_X", error, fell_back).has_value());
}

BOOST_AUTO_TEST_CASE(falls_back_to_the_current_folder) {
  LoggerTestDir dir;
  const auto old_cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path);
  std::ofstream("plain_file") << "x";
  std::string error;
  bool fell_back = false;
  auto path = createLogFolder("plain_file/sub", "LOG_Y", error, fell_back);
  std::filesystem::current_path(old_cwd);
  BOOST_REQUIRE(path);
  BOOST_TEST(*path == "./LOG_Y");
  BOOST_TEST(fell_back);
  BOOST_TEST(std::filesystem::is_directory(dir.path / "LOG_Y"));
}

BOOST_AUTO_TEST_CASE(fails_clearly_when_nowhere_works) {
  LoggerTestDir dir;
  const auto old_cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path);
  std::ofstream("LOG_Z") << "a file in the way";
  std::string error;
  bool fell_back = false;
  auto path = createLogFolder("no_such_parent", "LOG_Z", error, fell_back);
  std::filesystem::current_path(old_cwd);
  BOOST_TEST(!path);
  BOOST_TEST(error.find("Failed to create a logging directory") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(copied_file_names) {
  BOOST_TEST(copiedFileName("alpha.bhv") == "alpha._bhv");
  BOOST_TEST(copiedFileName("../missions/alpha.bhv") == "alpha._bhv");
  BOOST_TEST(copiedFileName("img/MIT_SP.tif") == "MIT_SP._tif");
  BOOST_TEST(copiedFileName("notes") == "notes._bak");
}

BOOST_AUTO_TEST_CASE(copies_into_the_folder) {
  LoggerTestDir dir;
  const std::string src = dir.str() + "/alpha.bhv";
  std::ofstream(src) << "Behavior = BHV_Waypoint\n";
  std::string error;
  auto dest = copyIntoLogFolder(src, dir.str(), error);
  BOOST_REQUIRE(dest);
  BOOST_TEST(*dest == dir.str() + "/alpha._bhv");
  BOOST_TEST(readFile(*dest) == "Behavior = BHV_Waypoint\n");
  BOOST_TEST(!copyIntoLogFolder(dir.str() + "/missing.bhv", dir.str(), error));
  BOOST_TEST(error.find("missing.bhv") != std::string::npos);
}
