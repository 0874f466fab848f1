// The nsplug program as launch scripts call it: run through a shell in the mission folder
// (includes are relative to the working directory), stdin not a terminal.
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestProcess.h"

namespace fs = std::filesystem;
using moos::test::TestProcess;

namespace {

struct MissionFolder {
  fs::path dir;
  MissionFolder() {
    std::string tmpl = (fs::temp_directory_path() / "nsplug_program_XXXXXX").string();
    dir = mkdtemp(tmpl.data());
  }
  ~MissionFolder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  void write(const std::string& name, const std::string& text) const {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir / name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  struct Result {
    int status = -1;
    std::string out, err;
  };
  // `args` is the shell-quoted argument string after `nsplug`.
  Result nsplug(const std::string& args) const {
    TestProcess p("/bin/sh", {"-c", "cd '" + dir.string() + "' && exec '" +
                                        moos::test::binaryPath("nsplug") + "' " + args});
    std::optional<int> status = p.waitExit(10);
    BOOST_REQUIRE_MESSAGE(status, "nsplug did not finish");
    return {WIFEXITED(*status) ? WEXITSTATUS(*status) : -1, p.output(), p.errorOutput()};
  }
};

const char* kMeta = R"(ServerHost = localhost
ServerPort = $(MOOS_PORT)
Community  = $(VNAME)
#include plugs/plug_origin_warp.moos
ProcessConfig = ANTLER
{
  MSBetweenLaunches = 100
  Run = MOOSDB @ NewConsole = false
#ifdef LAUNCH_GUI yes
  Run = pMarineViewer @ NewConsole = false
#endif
  Run = pShare @ NewConsole = false
}
)";

}  // namespace

BOOST_AUTO_TEST_CASE(launch_script_form) {
  MissionFolder m;
  m.write("meta_vehicle.moos", kMeta);
  m.write("plugs/plug_origin_warp.moos", "MOOSTimeWarp = $(WARP)\n");
  MissionFolder::Result r =
      m.nsplug("meta_vehicle.moos targ_abe.moos --strict --force WARP=10 VNAME=abe MOOS_PORT=9001");
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "");
  BOOST_CHECK_EQUAL(r.err, "");
  BOOST_CHECK_EQUAL(m.read("targ_abe.moos"),
                    "ServerHost = localhost\nServerPort = 9001\nCommunity  = abe\n"
                    "MOOSTimeWarp = 10\n\nProcessConfig = ANTLER\n{\n"
                    "  MSBetweenLaunches = 100\n  Run = MOOSDB @ NewConsole = false\n"
                    "  Run = pShare @ NewConsole = false\n}\n\n");
}

BOOST_AUTO_TEST_CASE(strict_failure_names_the_line_on_stdout) {
  MissionFolder m;
  m.write("meta_vehicle.moos", kMeta);
  m.write("plugs/plug_origin_warp.moos", "MOOSTimeWarp = $(WARP)\n");
  MissionFolder::Result r = m.nsplug("meta_vehicle.moos targ.moos -s -f VNAME=abe MOOS_PORT=1");
  BOOST_CHECK_EQUAL(r.status, 1);
  // The warning is plain text when stdout is not a terminal.
  BOOST_CHECK_EQUAL(r.out,
                    "Warning: The following line of meta_vehicle.moos  (creating targ.moos)\n"
                    "  may contain an undefined macro on Line: 1\n> MOOSTimeWarp = $(WARP)\n");
  BOOST_CHECK(!fs::exists(m.dir / "targ.moos"));
}

BOOST_AUTO_TEST_CASE(existing_output_without_force_and_without_a_terminal) {
  MissionFolder m;
  m.write("in.moos", "a = $(A)\n");
  m.write("out.moos", "old\n");
  MissionFolder::Result r = m.nsplug("in.moos out.moos A=1");
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out,
                    "Warning: File out.moos already exists. Replace? (y/N)\n"
                    "Aborted: The file out.moos will not be created\n");
  BOOST_CHECK_EQUAL(m.read("out.moos"), "old\n");
  r = m.nsplug("in.moos out.moos A=1 -i -f");
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(m.read("out.moos"), "a = 1\n\n");
}

BOOST_AUTO_TEST_CASE(usage_errors) {
  MissionFolder m;
  MissionFolder::Result r = m.nsplug("");
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out, "Aborted: An input file must be provided.\n");
  r = m.nsplug("--help");
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK(r.out.find("Usage: nsplug INPUT OUTPUT") != std::string::npos);
}
