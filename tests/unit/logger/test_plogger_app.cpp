#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "InProcessComms.h"
#include "LoggerTestDir.h"
#include "MOOSTime.h"
#include "PLogger.h"

namespace fs = std::filesystem;

namespace {

// pLogger on a mission written into a private folder, driven step by step.
struct Fixture {
  LoggerTestDir dir;
  InProcessComms comms{"pLogger", "alpha"};
  PLogger app;
  std::string mission_path;
  bool time_stamp = false;  // plain names keep file() simple

  bool start(const std::string& block, const std::string& globals = "") {
    mission_path = dir.str() + "/m.moos";
    const std::string text =
        globals + "ProcessConfig = pLogger\n{\n  File = LOG\n" +
        "  FileTimeStamp = " + (time_stamp ? "true" : "false") + "\n  PATH = " + dir.str() + "\n" +
        "  LoggingDirectorySummaryFile = " + dir.str() + "/last\n" + block + "}\n";
    std::ofstream(mission_path) << text;
    std::string error;
    auto mission = MissionFile::load(mission_path, error);
    if (!mission || !app.StartUp("pLogger", *mission, comms)) return false;
    comms.Connect();
    app.Step();
    return true;
  }
  std::string file(const std::string& ext) const { return dir.str() + "/LOG/LOG." + ext; }
  // Shuts down as on SIGTERM; returns whether the app asked to quit.
  bool shutdown() {
    app.RequestShutdown();
    return !app.Step();
  }
  std::vector<std::string> posted(const std::string& var) const {
    std::vector<std::string> out;
    for (const CMOOSMsg& m : comms.PostedTo(var)) out.push_back(m.GetString());
    return out;
  }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(subscribes_to_log_variables_commands_and_system_vars) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = NAV_X @ 0.5\n  Log = NAV_Y\n  Log = NAV_X @ 9\n"));
  const auto& vars = f.comms.Subscriptions().vars();
  BOOST_TEST(vars.at("NAV_X") == 0.5);  // the second Log of NAV_X is ignored
  BOOST_TEST(vars.at("NAV_Y") == 2.0);
  BOOST_TEST(vars.at("MOOS_DEBUG") == 0.0);
  BOOST_TEST(vars.at("MOOS_SYSTEM") == 0.0);
  BOOST_TEST(vars.count("PLOGGER_CMD") == 1u);
  BOOST_TEST(vars.count("LOGGER_RESTART") == 1u);
  BOOST_TEST(f.comms.Subscriptions().wildcards().empty());
  BOOST_TEST(f.posted("LOGGER_DIRECTORY") == std::vector<std::string>{f.dir.str() + "/LOG"});
  BOOST_TEST(f.shutdown());
}

BOOST_AUTO_TEST_CASE(logs_only_what_was_asked_for) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = NAV_X @ 0\n"));
  const double now = MOOSTime();
  f.comms.Deliver("NAV_X", 12.5, "uSim", now);
  f.comms.Deliver("OTHER", 1.0, "uSim", now);
  f.comms.Deliver("MOOS_DEBUG", std::string("hello"), "pHelmIvP", now);
  f.app.Step();
  BOOST_TEST(f.shutdown());
  const std::string alog = readFile(f.file("alog"));
  BOOST_TEST(contains(alog, " NAV_X                uSim            12.50000     \n"));
  BOOST_TEST(contains(alog, " MOOS_DEBUG           pHelmIvP        hello \n"));
  BOOST_TEST(!contains(alog, "OTHER"));
  BOOST_TEST(
      contains(readFile(f.file("ylog")), " MOOS_DEBUG           pHelmIvP             hello"));
  BOOST_TEST(contains(readFile(f.file("_moos")), "  Log = NAV_X @ 0\n"));
  BOOST_TEST(readFile(f.dir.str() + "/last") ==
             "LastOpenedLoggingDirectory=" + f.dir.str() + "/LOG\n");
}

BOOST_AUTO_TEST_CASE(wildcard_logging_with_omissions_and_exclusion_log) {
  Fixture f;
  BOOST_REQUIRE(
      f.start("  WildCardLogging = true\n  WildCardOmitPattern = *_STATUS\n"
              "  WildCardExclusionLog = true\n"));
  BOOST_TEST(f.comms.Subscriptions().wildcards().count({"*", "*"}) == 1u);
  const double now = MOOSTime();
  f.comms.Deliver("NAV_X", 1.0, "uSim", now);
  f.comms.Deliver("PHELMIVP_STATUS", std::string("ok"), "pHelmIvP", now);
  f.app.Step();
  BOOST_TEST(f.shutdown());
  BOOST_TEST(contains(readFile(f.file("alog")), " NAV_X "));
  BOOST_TEST(!contains(readFile(f.file("alog")), "PHELMIVP_STATUS"));
  BOOST_TEST(contains(readFile(f.file("xlog")), " PHELMIVP_STATUS "));
}

BOOST_AUTO_TEST_CASE(no_block_means_wildcard_logging) {
  Fixture f;
  const std::string path = f.dir.str() + "/bare.moos";
  std::ofstream(path) << "GlobalLogPath = " << f.dir.str() << "\n";
  std::string error;
  auto mission = MissionFile::load(path, error);
  BOOST_REQUIRE(mission);
  BOOST_REQUIRE(f.app.StartUp("pLogger", *mission, f.comms));
  BOOST_TEST(f.comms.Subscriptions().wildcards().count({"*", "*"}) == 1u);
  const auto dirs = f.posted("LOGGER_DIRECTORY");
  BOOST_REQUIRE(dirs.size() == 1u);
  BOOST_TEST(dirs[0].rfind(f.dir.str() + "/MOOSLog_", 0) == 0u);
  f.app.RequestShutdown();
  f.app.Step();
  fs::remove("./.LastOpenedMOOSLogDirectory");
}

BOOST_AUTO_TEST_CASE(copy_file_and_log_requests) {
  Fixture f;
  BOOST_REQUIRE(f.start(""));
  std::ofstream(f.dir.str() + "/alpha.bhv") << "Behavior = BHV_Loiter\n";
  const double now = MOOSTime();
  f.comms.Deliver("PLOGGER_CMD", "COPY_FILE_REQUEST = " + f.dir.str() + "/alpha.bhv", "pHelmIvP",
                  now);
  f.comms.Deliver("PLOGGER_CMD", std::string("LOG_REQUEST = DEPLOY @ 0"), "uPokeDB", now);
  // A command as old as a subscription's first delivery does nothing.
  f.comms.Deliver("PLOGGER_CMD", std::string("LOG_REQUEST = OLD @ 0"), "uPokeDB", now - 60);
  f.app.Step();
  BOOST_TEST(readFile(f.dir.str() + "/LOG/alpha._bhv") == "Behavior = BHV_Loiter\n");
  BOOST_TEST(f.comms.Subscriptions().vars().count("DEPLOY") == 1u);
  BOOST_TEST(f.comms.Subscriptions().vars().count("OLD") == 0u);
  f.comms.Deliver("DEPLOY", std::string("true"), "uPokeDB", MOOSTime());
  f.app.Step();
  BOOST_TEST(f.shutdown());
  BOOST_TEST(contains(readFile(f.file("alog")), " DEPLOY               uPokeDB         true \n"));
}

BOOST_AUTO_TEST_CASE(restart_opens_a_new_session) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = A @ 0\n"));
  f.comms.Deliver("LOGGER_RESTART", std::string("true"), "uPokeDB", MOOSTime());
  f.app.Step();
  f.app.Step();
  const auto notes = f.posted("MOOS_DEBUG");
  BOOST_REQUIRE(notes.size() >= 2u);
  BOOST_TEST(notes[0] == "Closing : " + f.dir.str() + "/LOG");
  BOOST_TEST(notes[1] == "Now Logging to : " + f.dir.str() + "/LOG");
  BOOST_TEST(f.posted("LOGGER_DIRECTORY").size() == 2u);
  f.comms.Deliver("A", 1.0, "x", MOOSTime());
  f.app.Step();
  BOOST_TEST(f.shutdown());
  BOOST_TEST(contains(readFile(f.file("alog")), " A                    x "));
}

BOOST_AUTO_TEST_CASE(restart_with_stamped_names_keeps_both_sessions) {
  Fixture f;
  f.time_stamp = true;
  BOOST_REQUIRE(f.start("  Log = A @ 0\n"));
  f.comms.Deliver("A", 1.0, "first", MOOSTime());
  f.app.Step();
  f.comms.Deliver("LOGGER_RESTART", std::string("true"), "uPokeDB", MOOSTime());
  f.app.Step();
  f.comms.Deliver("A", 2.0, "second", MOOSTime());
  f.app.Step();
  BOOST_TEST(f.shutdown());
  const auto dirs = f.posted("LOGGER_DIRECTORY");
  BOOST_REQUIRE(dirs.size() == 2u);
  BOOST_TEST(dirs[0] != dirs[1]);
  auto alog_of = [](const std::string& folder) {
    return readFile(folder + "/" + fs::path(folder).filename().string() + ".alog");
  };
  BOOST_TEST(contains(alog_of(dirs[0]), " first "));
  BOOST_TEST(contains(alog_of(dirs[1]), " second "));
}

BOOST_AUTO_TEST_CASE(sync_log_rows) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = X @ 0\n  Log = Y @ 0, NOSYNC\n  SyncLog = true @ 0.1\n"));
  f.comms.Deliver("X", 4.5, "s", MOOSTime());
  f.app.Step();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  f.app.Step();
  BOOST_TEST(f.shutdown());
  const std::string slog = readFile(f.file("slog"));
  BOOST_TEST(contains(slog, "%%   (2) X\n"));
  BOOST_TEST(!contains(slog, ") Y\n"));
  BOOST_TEST(contains(slog, " 4.5 "));
}

BOOST_AUTO_TEST_CASE(monitored_variable_that_stays_away) {
  Fixture f;
  // At warp 100 the 10 s of MOOS time pass in 0.1 s.
  BOOST_REQUIRE(f.start("  Log = GPS @ 0, MONITOR\n", "MOOSTimeWarp = 100\n"));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  f.app.Step();
  f.app.Step();
  BOOST_TEST(f.posted("MOOS_DEBUG") ==
             std::vector<std::string>{"pLogger: Monitored Variable \"GPS\" is not appearing"});
  BOOST_TEST(f.shutdown());
}

BOOST_AUTO_TEST_CASE(mail_waiting_at_shutdown_is_written) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = V @ 0\n"));
  const double now = MOOSTime();
  f.app.RequestShutdown();
  // Mail still trickling in from the DB while pLogger shuts down: gaps shorter than the
  // quiet period it waits for.
  std::thread db([&] {
    for (int i = 0; i < 1000; ++i) {
      f.comms.Deliver("V", static_cast<double>(i), "x", now);
      if (i % 100 == 99) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  BOOST_TEST(!f.app.Step());
  db.join();
  const std::string alog = readFile(f.file("alog"));
  size_t n = 0;
  for (size_t at = alog.find(" V "); at != std::string::npos; at = alog.find(" V ", at + 1)) ++n;
  BOOST_TEST(n == 1000u);
}

BOOST_AUTO_TEST_CASE(external_community_marks_use_the_dbs_name) {
  Fixture f;
  BOOST_REQUIRE(f.start("  Log = R @ 0\n  MarkExternalCommunityMessages = true\n"));
  CMOOSMsg away(MOOS_NOTIFY, "R", std::string("from abe"), MOOSTime());
  away.SetSource("pShare");
  away.m_sOriginatingCommunity = "abe";
  f.comms.Deliver(away);
  f.comms.Deliver("R", std::string("local"), "uSim", MOOSTime());
  f.app.Step();
  BOOST_TEST(f.shutdown());
  const std::string alog = readFile(f.file("alog"));
  BOOST_TEST(contains(alog, " pShare@abe      from abe \n"));
  BOOST_TEST(contains(alog, " uSim            local \n"));
}

BOOST_AUTO_TEST_CASE(unwritable_place_fails_start_up) {
  Fixture f;
  std::ofstream(f.dir.str() + "/LOG") << "a file in the way";
  const auto old = fs::current_path();
  fs::current_path(f.dir.path);
  std::ofstream("LOG") << "and here too";
  const bool started = f.start("");
  fs::current_path(old);
  BOOST_TEST(!started);
}

// /dev/full fails every write with ENOSPC, as a full disk does; a symlink puts it where
// pLogger will write.
BOOST_AUTO_TEST_CASE(full_disk_at_start_up_is_an_error) {
  Fixture f;
  fs::create_directories(f.dir.path / "LOG");
  fs::create_symlink("/dev/full", f.dir.path / "LOG" / "LOG.alog");
  BOOST_TEST(!f.start(""));
}

BOOST_AUTO_TEST_CASE(full_disk_while_running_is_a_run_warning) {
  Fixture f;
  fs::create_directories(f.dir.path / "LOG");
  fs::create_symlink("/dev/full", f.dir.path / "LOG" / "LOG.blog");  // no header to fail on
  BOOST_REQUIRE(f.start("  Log = IMG @ 0\n  Log = A @ 0\n"));
  const std::string bytes("\x01\x02\x03", 3);
  CMOOSMsg img(MOOS_NOTIFY, "IMG", bytes.data(), bytes.size(), MOOSTime());
  img.SetSource("iCam");
  f.comms.Deliver(img);
  f.app.Step();
  bool warned = false;
  for (int i = 0; i < 100 && !warned; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    f.app.Step();
    for (const std::string& note : f.posted("MOOS_DEBUG"))
      warned = warned || (contains(note, "log write failed") && contains(note, "LOG.blog"));
  }
  BOOST_TEST(warned);
  f.comms.Deliver("A", 1.0, "x", MOOSTime());  // the other files keep working
  f.app.Step();
  BOOST_TEST(f.shutdown());
  BOOST_TEST(contains(readFile(f.file("alog")), " A                    x "));
  BOOST_TEST(contains(readFile(f.file("alog")), "<MOOS_BINARY>File=LOG.blog,Offset="));
}
