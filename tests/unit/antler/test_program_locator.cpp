#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "ProgramLocator.h"

namespace fs = std::filesystem;

namespace {

struct Folders {
  fs::path root;
  Folders() {
    std::string tmpl = (fs::temp_directory_path() / "locator_XXXXXX").string();
    root = mkdtemp(tmpl.data());
    for (const char* d : {"own", "p1", "p2"}) fs::create_directory(root / d);
  }
  ~Folders() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string program(const char* dir, const char* name, bool executable = true) {
    fs::path p = root / dir / name;
    std::ofstream(p) << "#!/bin/sh\n";
    fs::permissions(p, executable ? fs::perms::owner_all : fs::perms::owner_read);
    return p.string();
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(own_folder_first_then_path) {
  Folders f;
  std::string own = (f.root / "own").string();
  std::string path = (f.root / "p1").string() + ":" + (f.root / "p2").string();
  std::string in_p2 = f.program("p2", "pApp");
  BOOST_CHECK_EQUAL(locateProgram("pApp", own, path).value(), in_p2);
  std::string in_own = f.program("own", "pApp");
  BOOST_CHECK_EQUAL(locateProgram("pApp", own, path).value(), in_own);
  f.program("p1", "pPlain", false);  // not executable: skipped
  std::string plain = f.program("p2", "pPlain");
  BOOST_CHECK_EQUAL(locateProgram("pPlain", own, path).value(), plain);
  BOOST_CHECK(!locateProgram("pNone", own, path));
  BOOST_CHECK(!locateProgram("", own, path));
  BOOST_CHECK(!locateProgram("p1", own, f.root.string()));  // folders are not programs
}

BOOST_AUTO_TEST_CASE(names_with_a_slash_are_used_as_they_are) {
  Folders f;
  std::string p = f.program("p1", "pApp");
  BOOST_CHECK_EQUAL(locateProgram(p, "", "").value(), p);
  BOOST_CHECK(!locateProgram((f.root / "p1" / "pNope").string(), "", ""));
  BOOST_CHECK(!executableDirectory().empty());
}
