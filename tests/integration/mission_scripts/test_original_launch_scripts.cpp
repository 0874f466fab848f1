// The original fleet missions' own scripts with our programs on PATH
// (../shared/fixtures/missions/m2_berta and m34_bo_alpha, copied to a scratch folder):
//   - `launch.sh --just_make 10`: init_field.sh calls pickpos, launch_vehicle.sh and
//     launch_shoreside.sh call nsplug; the vehicle names, colors and speeds reach the
//     target files;
//   - `launch.sh --nogui 10` on a terminal, in a network namespace of its own (the mission
//     has fixed ports): every community starts under pAntler (the missing viewer is
//     skipped), the script's final `uMAC --paused targ_shoreside.moos` shows the shoreside
//     and its apps and takes keys, and ktm in that folder stops it all, after which the
//     script ends by itself.
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "PtyProcess.h"
#include "TestProcess.h"

namespace fs = std::filesystem;
using moos::test::TestProcess;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A copy of a fixture mission, writable, removed at the end (kept with KEEP_MISSION_DIRS).
struct MissionCopy {
  fs::path dir;
  explicit MissionCopy(const std::string& mission) {
    std::string tmpl = (fs::temp_directory_path() / "scripts_test.XXXXXX").string();
    BOOST_REQUIRE(mkdtemp(tmpl.data()));
    dir = fs::path(tmpl) / mission;
    fs::copy(fs::path(env("MOOSIVP_SHARED")) / "fixtures/missions" / mission, dir,
             fs::copy_options::recursive);
    for (const auto& e : fs::recursive_directory_iterator(dir))
      fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
  }
  ~MissionCopy() {
    if (env("KEEP_MISSION_DIRS").empty()) {
      std::error_code ec;
      fs::remove_all(dir.parent_path(), ec);
    }
  }
};

// Whatever is left of the runs in `dir` is stopped on every way out of a test.
struct KtmGuard {
  fs::path dir;
  ~KtmGuard() {
    TestProcess k("ktm", {"--dir=" + dir.string(), "--grace=5"});
    k.waitExit(30);
  }
};

std::string shell(const fs::path& dir, const std::string& command) {
  return "cd '" + dir.string() + "' && PATH='" + env("MOOSIVP_BIN") + "':\"$PATH\" && " + command;
}

// unshare -n needs root; a user namespace (-r) may do instead.
std::vector<std::string> netnsPrefix() {
  for (std::vector<std::string> p : {std::vector<std::string>{"-n"}, {"-rn"}}) {
    std::vector<std::string> args = p;
    args.push_back("true");
    TestProcess probe("/usr/bin/unshare", args);
    auto st = probe.waitExit(10);
    if (st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) return p;
  }
  return {};
}

}  // namespace

BOOST_AUTO_TEST_CASE(just_make_runs_pickpos_and_nsplug_for_both_fleets) {
  for (const std::string mission : {"m2_berta", "m34_bo_alpha"}) {
    BOOST_TEST_CONTEXT(mission) {
      MissionCopy copy(mission);
      TestProcess p("/bin/bash", {"-c", shell(copy.dir, "./launch.sh --just_make 10")});
      auto st = p.waitExit(60);
      BOOST_REQUIRE(st);
      BOOST_TEST((WIFEXITED(*st) && WEXITSTATUS(*st) == 0), p.output() << p.errorOutput());
      BOOST_TEST(slurp(copy.dir / "vnames.txt") == "abe\nben\n");
      BOOST_TEST(slurp(copy.dir / "vcolors.txt") == "yellow\nred\n");
      BOOST_TEST(slurp(copy.dir / "vspeeds.txt") == "2\n2\n");
      const std::string abe = slurp(copy.dir / "targ_abe.moos");
      BOOST_TEST((contains(abe, "Community  = abe") || contains(abe, "Community = abe")), abe);
      BOOST_TEST(contains(abe, "MOOSTimeWarp = 10"), abe);
      BOOST_TEST(fs::exists(copy.dir / "targ_ben.bhv"));
      BOOST_TEST(contains(slurp(copy.dir / "targ_shoreside.moos"), "pRealm"));
      BOOST_TEST(contains(p.output(), "Targ files made"), p.output());
    }
  }
}

BOOST_AUTO_TEST_CASE(launch_nogui_ends_in_umac_and_ktm_stops_the_fleet) {
  const std::vector<std::string> ns = netnsPrefix();
  if (ns.empty()) {
    BOOST_TEST_MESSAGE(
        "cannot make a network namespace (needs root or user namespaces): "
        "the fixed-port launch is not run");
    return;
  }
  MissionCopy copy("m2_berta");
  KtmGuard guard{copy.dir};
  std::vector<std::string> args = ns;
  args.insert(args.end(),
              {"/bin/bash", "-c",
               "ip link set lo up && " + shell(copy.dir, "exec ./launch.sh --nogui 10")});
  PtyProcess launch("/usr/bin/unshare", args);
  BOOST_REQUIRE_MESSAGE(launch.waitForOutput("Done Launching Shoreside Community", 60),
                        launch.output());
  // uMAC, started paused by the script, finds the shoreside's apps.
  BOOST_REQUIRE_MESSAGE(launch.waitForOutput("a   shoreside", 60), launch.output());
  BOOST_TEST(contains(launch.output(), "PAUSED"));
  launch.mark();
  launch.type("a");
  BOOST_TEST(launch.waitForOutput("Node: shoreside", 10));
  BOOST_TEST(launch.waitForOutput("pRealm", 10));
  BOOST_TEST(launch.waitForOutput("uProcessWatch", 10));

  // ktm in the mission folder stops the three communities and the uMAC; the script then
  // halts its own group and ends.
  TestProcess k("ktm", {"--dir=" + copy.dir.string()});
  auto st = k.waitExit(90);
  BOOST_REQUIRE(st);
  BOOST_TEST((WIFEXITED(*st) && WEXITSTATUS(*st) == 0), k.output() << k.errorOutput());
  for (const char* part : {"pAntler(", "uMAC(", "MOOSDB(", "pRealm(", "uProcessWatch("})
    BOOST_TEST(contains(k.output(), part), k.output());
  BOOST_TEST(launch.waitExit(30).has_value());
  TestProcess after("ktm", {"--dir=" + copy.dir.string(), "-n"});
  after.waitExit(30);
  BOOST_TEST(contains(after.output(), "no MOOS processes of yours"), after.output());
}
