// pLogger as a user runs it: a real MOOSDB, pLogger started on a .moos file, test clients
// publishing a known stream, then SIGTERM/SIGINT. The files on disk must hold exactly
// what was published (count, order, values, sources, binary payloads), in a folder named
// as documented, with the mission file copied beside them.
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "GzipMember.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace fs = std::filesystem;
using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "plogger_it_XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The only log folder under `parent`.
fs::path findFolder(const fs::path& parent, const std::string& prefix) {
  fs::path found;
  for (const auto& e : fs::directory_iterator(parent))
    if (e.is_directory() && e.path().filename().string().rfind(prefix, 0) == 0) found = e.path();
  return found;
}

// One data line of the .alog, split the way the documented layout puts it.
struct Entry {
  double time = 0;
  std::string var, src, value;
};

// Splits at the fixed columns (time 15, variable 20, source 15, each plus a blank) for
// names that fit, and drops the trailing blank of the value.
Entry parseEntry(const std::string& line) {
  Entry e;
  e.time = std::atof(line.substr(0, 15).c_str());
  auto trim = [](std::string s) { return s.substr(0, s.find_last_not_of(' ') + 1); };
  e.var = trim(line.substr(16, 20));
  e.src = trim(line.substr(37, 15));
  e.value = line.size() > 53 ? line.substr(53) : "";
  if (!e.value.empty() && e.value.back() == ' ') e.value.pop_back();
  return e;
}

std::vector<Entry> entries(const std::string& alog_text) {
  std::vector<Entry> out;
  for (const std::string& l : lines(alog_text))
    // Multi-line string values (the DB's summaries) leave continuation lines; skip them.
    if (l.size() >= 53 && (std::isdigit(static_cast<unsigned char>(l[0])) || l[0] == '-'))
      out.push_back(parseEntry(l));
  return out;
}

double logStart(const std::string& alog_text) {
  for (const std::string& l : lines(alog_text))
    if (l.rfind("%% LOGSTART", 0) == 0) return std::atof(l.substr(11).c_str());
  return 0;
}

// Waits for the client's earlier messages to have been processed by the DB.
void barrier(WireTestClient& c) {
  c.serverRequest("VAR_SUMMARY");
  c.collect([](const CMOOSMsg& m) { return m.GetKey() == "VAR_SUMMARY"; }, 10);
}

std::string fixed5(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%-12.5f", v);  // a double value column, padding included
  return buf;
}

// Runs pLogger in `dir` (the child inherits the working folder).
struct Logger {
  std::unique_ptr<TestProcess> process;
  Logger(const TempDir& dir, const std::string& mission, const std::string& run_name = "") {
    const fs::path old = fs::current_path();
    fs::current_path(dir.path);
    std::vector<std::string> args{mission};
    if (!run_name.empty()) args.push_back(run_name);
    process = std::make_unique<TestProcess>("pLogger", args);
    fs::current_path(old);
  }
};

// A .alog.gz as text; empty while it is no valid gzip (yet).
std::string readGzipFile(const fs::path& p) {
  std::string error;
  return gunzip(readFile(p), error).value_or("");
}

// The .alog (or .alog.gz) in `folder`, as text.
std::string readAlog(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".alog") return readFile(e.path());
    if (name.size() > 8 && name.substr(name.size() - 8) == ".alog.gz")
      return readGzipFile(e.path());
  }
  return "";
}

// Polls, publishing PROBE each time, until the .alog of the only folder under `parent`
// starting with `prefix` contains `text`: pLogger is connected and has written that far.
bool waitUntilAlogHas(WireTestClient& c, const fs::path& parent, const std::string& prefix,
                      const std::string& text) {
  for (int i = 0; i < 200; ++i) {
    c.notify("PROBE", static_cast<double>(i));
    fs::path folder = findFolder(parent, prefix);
    if (!folder.empty() && readAlog(folder).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// Publishes PROBE until it shows in the .alog, so pLogger is connected and subscribed.
bool waitUntilLogging(WireTestClient& c, const fs::path& parent, const std::string& prefix) {
  return waitUntilAlogHas(c, parent, prefix, " PROBE ");
}

struct Expected {
  std::string var, src, value;
  double time = 0;
};

}  // namespace

BOOST_AUTO_TEST_CASE(known_stream_is_logged_exactly) {
  TempDir dir;
  MOOSDBProcess db({"--moos_community=itest"});
  fs::create_directories(dir.path / "logs");
  const std::string mission_text =
      "ServerHost = localhost\nServerPort = " + std::to_string(db.port()) +
      "\nCommunity = itest\n\nProcessConfig = pLogger\n{\n  AppTick = 10\n  File = LOG_IT\n"
      "  PATH = " +
      (dir.path / "logs").string() +
      "/\n  LogAuxSrc = true\n"
      "  WildCardLogging = true\n  WildCardOmitPattern = DB_*, *_STATUS\n"
      "  WildCardOmitPattern = LOGGER_DIRECTORY\n  WildCardExclusionLog = true\n"
      "  Log = SLOW @ 3600\n}\n";
  const fs::path mission = dir.path / "it.moos";
  writeFile(mission, mission_text);
  writeFile(dir.path / "alpha.bhv", "Behavior = BHV_Waypoint\n{\n}\n");

  Logger logger(dir, mission.string());
  WireTestClient a(db.port()), b(db.port());
  BOOST_REQUIRE(a.handshake("pubA").GetMsgType() == MOOS_WELCOME);
  BOOST_REQUIRE(b.handshake("pubB").GetMsgType() == MOOS_WELCOME);
  BOOST_REQUIRE(waitUntilLogging(a, dir.path / "logs", "LOG_IT_"));

  std::vector<Expected> expected_a, expected_b, excluded;
  std::vector<std::string> payloads;
  // A burst of doubles and strings from A, in packets of 50 as a busy client sends them.
  std::vector<CMOOSMsg> packet;
  for (int i = 0; i < 20000; ++i) {
    CMOOSMsg m = (i % 3 == 0) ? a.makeNotify("TEXT_A", "item " + std::to_string(i) + ", x=y z")
                              : a.makeNotify("NUM_A", i * 0.25 - 100);
    if (i % 7 == 0) m.SetSourceAux("aux" + std::to_string(i % 5));
    const std::string src = m.GetSourceAux().empty() ? "pubA" : "pubA:" + m.GetSourceAux();
    expected_a.push_back(
        {m.GetKey(), src, m.IsDouble() ? fixed5(m.GetDouble()) : m.GetString(), m.GetTime()});
    packet.push_back(m);
    if (packet.size() == 50) a.send(packet), packet.clear();
  }
  // B: binary payloads (NUL and newline bytes included), excluded and rate-limited variables.
  for (int i = 0; i < 50; ++i) {
    std::string bytes("\x00\n\xff", 3);
    bytes += std::string(static_cast<size_t>(i), static_cast<char>('a' + i % 26));
    CMOOSMsg m = b.makeNotify("BIN_B", bytes, MOOS_BINARY_STRING);
    payloads.push_back(bytes);
    expected_b.push_back({"BIN_B", "pubB", "", m.GetTime()});
    CMOOSMsg x = b.makeNotify("X_STATUS", "n=" + std::to_string(i));
    excluded.push_back({"X_STATUS", "pubB", x.GetString(), x.GetTime()});
    CMOOSMsg slow = b.makeNotify("SLOW", static_cast<double>(i));
    if (i == 0) expected_b.push_back({"SLOW", "pubB", fixed5(0), slow.GetTime()});
    b.send({m, x, slow});
  }
  b.notify("PLOGGER_CMD", "COPY_FILE_REQUEST = " + (dir.path / "alpha.bhv").string());
  barrier(a);
  barrier(b);
  // Straight after the DB has taken everything: the signal must not lose what is in flight.
  const int status = logger.process->stop(SIGTERM, 15);
  BOOST_TEST(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 0);

  // Folder and file names.
  const fs::path folder = findFolder(dir.path / "logs", "LOG_IT_");
  BOOST_REQUIRE(!folder.empty());
  const std::string root = folder.filename().string();
  BOOST_TEST(
      std::regex_match(root, std::regex(R"(LOG_IT_\d{1,2}_\d{1,2}_\d{4}_____\d\d_\d\d_\d\d)")));
  for (const char* ext : {".alog", ".blog", ".ylog", ".xlog", "._moos"})
    BOOST_TEST(fs::exists(folder / (root + ext)), root + ext);
  BOOST_TEST(readFile(folder / "alpha._bhv") == "Behavior = BHV_Waypoint\n{\n}\n");

  // Header.
  const std::string alog = readFile(folder / (root + ".alog"));
  const auto header = lines(alog);
  BOOST_REQUIRE(header.size() > 5);
  const std::string banner(59, '%');
  BOOST_TEST(header[0] == banner);
  BOOST_TEST(header[1] == "%% LOG FILE:       " + (dir.path / "logs").string() + "/" + root + "/" +
                              root + ".alog");
  BOOST_TEST(header[2].rfind("%% FILE OPENED ON  ", 0) == 0u);
  BOOST_TEST(std::regex_match(header[3], std::regex(R"(%% LOGSTART {8} *\d{10}(\.\d{1,6})?)")));
  BOOST_TEST(header[3].size() == 39u);  // 20 columns for the value
  BOOST_TEST(header[4] == banner);
  const double start = logStart(alog);

  // Mission file copy: banner, verbatim text, one empty line.
  const std::string moos_copy = readFile(folder / (root + "._moos"));
  const std::string copy_path = (dir.path / "logs").string() + "/" + root + "/" + root + "._moos";
  BOOST_TEST(moos_copy.find("%% LOG FILE:       " + copy_path + "\n") != std::string::npos);
  BOOST_TEST(moos_copy.size() > mission_text.size());
  BOOST_TEST(moos_copy.substr(moos_copy.size() - mission_text.size() - 1) == mission_text + "\n");

  // Entries, per publisher in publishing order.
  std::map<std::string, std::vector<Entry>> by_client;
  for (const Entry& e : entries(alog)) {
    BOOST_TEST(e.var != "X_STATUS");
    BOOST_TEST(e.var.rfind("DB_", 0) != 0u);
    if (e.src.rfind("pubA", 0) == 0 && e.var != "PROBE") by_client["A"].push_back(e);
    if (e.src.rfind("pubB", 0) == 0 && e.var != "PLOGGER_CMD") by_client["B"].push_back(e);
  }
  auto check = [&](const std::vector<Expected>& want, const std::vector<Entry>& got) {
    BOOST_TEST_REQUIRE(got.size() == want.size());
    size_t bad = 0;
    for (size_t i = 0; i < want.size(); ++i) {
      const bool same = got[i].var == want[i].var && got[i].src == want[i].src &&
                        (want[i].value.empty() || got[i].value == want[i].value) &&
                        std::fabs(got[i].time - (want[i].time - start)) < 2e-5;
      if (!same && bad++ < 5)
        BOOST_ERROR("entry " << i << ": got " << got[i].var << " " << got[i].src << " ["
                             << got[i].value << "] at " << got[i].time << ", want " << want[i].var
                             << " " << want[i].src << " [" << want[i].value << "] at "
                             << want[i].time - start);
    }
    BOOST_TEST(bad == 0u);
  };
  check(expected_a, by_client["A"]);
  check(expected_b, by_client["B"]);

  // Binary entries point at their payloads in the .blog.
  const std::string blog = readFile(folder / (root + ".blog"));
  size_t n = 0;
  const std::regex ref(R"(<MOOS_BINARY>File=(.+)\.blog,Offset=(\d+),Bytes=(\d+)</MOOS_BINARY>)");
  for (const Entry& e : by_client["B"]) {
    if (e.var != "BIN_B") continue;
    std::smatch m;
    BOOST_REQUIRE(std::regex_match(e.value, m, ref));
    BOOST_TEST(m[1].str() == root);
    const size_t offset = std::stoul(m[2].str()), bytes = std::stoul(m[3].str());
    BOOST_REQUIRE(offset + bytes <= blog.size());
    BOOST_TEST(blog.substr(offset, bytes) == payloads[n]);
    ++n;
  }
  BOOST_TEST(n == payloads.size());

  // The omitted variable went to the exclusion log instead.
  std::vector<Entry> xs;
  for (const Entry& e : entries(readFile(folder / (root + ".xlog"))))
    if (e.var == "X_STATUS") xs.push_back(e);
  check(excluded, xs);
}

// A value posted before pLogger started reaches it with its old stamp when pLogger
// subscribes (the MOOSDB sends current values on registration, as the original does), and
// is logged at its negative time: the original's logs hold such lines too (the first line
// of ../shared/fixtures/logs/alpha_warp10/alpha_warp10.alog is "-1.11114 APPCAST uQueryDB",
// s3_charlie's log has a hundred of them), and its tools read them (alogrm keeps that line).
BOOST_AUTO_TEST_CASE(value_from_before_the_log_start_is_logged_at_its_negative_time) {
  TempDir dir;
  MOOSDBProcess db;
  WireTestClient early(db.port());
  BOOST_REQUIRE(early.handshake("uEarly").GetMsgType() == MOOS_WELCOME);
  CMOOSMsg old = early.makeNotify("EARLY_NOTE", std::string("posted before pLogger"));
  old.m_dfTime -= 5;  // as if posted five seconds before pLogger started
  early.send({old});
  barrier(early);

  writeFile(dir.path / "m.moos", "ServerPort = " + std::to_string(db.port()) +
                                     "\nProcessConfig = pLogger\n{\n  File = LOG_EARLY\n"
                                     "  FileTimeStamp = false\n  WildCardLogging = true\n}\n");
  Logger logger(dir, (dir.path / "m.moos").string());
  BOOST_REQUIRE_MESSAGE(waitUntilLogging(early, dir.path, "LOG_EARLY"), logger.process->output());
  const int status = logger.process->stop(SIGTERM, 15);
  BOOST_TEST(WIFEXITED(status));

  const std::string alog = readFile(dir.path / "LOG_EARLY" / "LOG_EARLY.alog");
  const double start = logStart(alog);
  std::vector<std::string> found;
  for (const std::string& l : lines(alog))
    if (l.find(" EARLY_NOTE ") != std::string::npos) found.push_back(l);
  BOOST_REQUIRE_EQUAL(found.size(), 1u);
  const Entry e = parseEntry(found[0]);
  BOOST_TEST(e.src == "uEarly");
  BOOST_TEST(e.value == "posted before pLogger");
  BOOST_TEST(std::fabs(e.time - (old.GetTime() - start)) < 2e-5);
  BOOST_TEST(e.time < -4.9);
  BOOST_TEST(std::regex_search(found[0], std::regex(R"(^-\d+\.\d{5} +EARLY_NOTE +uEarly )")),
             found[0]);
}

BOOST_AUTO_TEST_CASE(sigint_also_loses_nothing) {
  TempDir dir;
  MOOSDBProcess db;
  const std::string mission_text = "ServerPort = " + std::to_string(db.port()) +
                                   "\nProcessConfig = pLogger\n{\n  File = LOG_INT\n"
                                   "  FileTimeStamp = false\n  Log = V @ 0\n  Log = PROBE @ 0\n}\n";
  writeFile(dir.path / "m.moos", mission_text);
  Logger logger(dir, (dir.path / "m.moos").string());
  WireTestClient c(db.port());
  c.handshake("pub");
  BOOST_REQUIRE(waitUntilLogging(c, dir.path, "LOG_INT"));
  std::vector<CMOOSMsg> packet;
  for (int i = 0; i < 200000; ++i) {
    packet.push_back(c.makeNotify("V", static_cast<double>(i)));
    if (packet.size() == 1000) c.send(packet), packet.clear();
  }
  barrier(c);
  const int status = logger.process->stop(SIGINT, 15);
  BOOST_TEST(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 0);
  std::vector<Entry> got;
  for (const Entry& e : entries(readFile(dir.path / "LOG_INT" / "LOG_INT.alog")))
    if (e.var == "V") got.push_back(e);
  BOOST_TEST_REQUIRE(got.size() == 200000u);
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i].value != fixed5(static_cast<double>(i))) {
      BOOST_ERROR("entry " << i << " is " << got[i].value);
      break;
    }
}

BOOST_AUTO_TEST_CASE(global_log_path_and_default_wildcard_logging) {
  TempDir dir;
  MOOSDBProcess db;
  const fs::path global = dir.path / "global";
  fs::create_directories(global);
  // No pLogger block: everything is logged, under GlobalLogPath, as MOOSLog_<stamp>.
  writeFile(dir.path / "m.moos", "ServerPort = " + std::to_string(db.port()) +
                                     "\nGlobalLogPath = " + global.string() + "\n");
  Logger logger(dir, (dir.path / "m.moos").string());
  WireTestClient c(db.port());
  c.handshake("pub");
  BOOST_TEST(waitUntilLogging(c, global, "MOOSLog_"));
  logger.process->stop(SIGTERM, 15);
  BOOST_TEST(fs::exists(dir.path / ".LastOpenedMOOSLogDirectory"));
  const fs::path folder = findFolder(global, "MOOSLog_");
  BOOST_TEST(readFile(dir.path / ".LastOpenedMOOSLogDirectory") ==
             "LastOpenedLoggingDirectory=" + folder.string() + "\n");
}

BOOST_AUTO_TEST_CASE(unwritable_place_is_a_clear_start_up_error) {
  TempDir dir;
  MOOSDBProcess db;
  writeFile(dir.path / "not_a_folder", "x");
  writeFile(dir.path / "LOG_BAD", "a file where the fallback folder would go");
  writeFile(dir.path / "m.moos", "ServerPort = " + std::to_string(db.port()) +
                                     "\nProcessConfig = pLogger\n{\n  File = LOG_BAD\n"
                                     "  FileTimeStamp = false\n  PATH = " +
                                     (dir.path / "not_a_folder").string() + "\n}\n");
  Logger logger(dir, (dir.path / "m.moos").string());
  auto status = logger.process->waitExit(10);
  BOOST_REQUIRE(status.has_value());
  BOOST_TEST(WIFEXITED(*status));
  BOOST_TEST(WEXITSTATUS(*status) != 0);
  BOOST_TEST(logger.process->errorOutput().find("Failed to create a logging directory") !=
             std::string::npos);
}

// CompressAlogs: a compressed and a plain logger side by side get the same traffic; after
// SIGTERM the .alog.gz is complete gzip and holds what the .alog does.
BOOST_AUTO_TEST_CASE(compressed_alog_matches_a_plain_run) {
  TempDir dir;
  MOOSDBProcess db;
  const std::string mission_text =
      "ServerPort = " + std::to_string(db.port()) +
      "\nProcessConfig = pLogger_plain\n{\n  File = LOG_PLAIN\n  FileTimeStamp = false\n"
      "  Log = V @ 0\n  Log = S @ 0\n  Log = PROBE @ 0\n}\n"
      "ProcessConfig = pLogger_gz\n{\n  File = LOG_GZ\n  FileTimeStamp = false\n"
      "  CompressAlogs = true\n  Log = V @ 0\n  Log = S @ 0\n  Log = PROBE @ 0\n}\n";
  writeFile(dir.path / "m.moos", mission_text);
  Logger plain(dir, (dir.path / "m.moos").string(), "pLogger_plain");
  Logger gz(dir, (dir.path / "m.moos").string(), "pLogger_gz");
  WireTestClient c(db.port());
  c.handshake("pub");
  BOOST_REQUIRE(waitUntilLogging(c, dir.path, "LOG_PLAIN"));
  BOOST_REQUIRE(waitUntilLogging(c, dir.path, "LOG_GZ"));
  std::vector<CMOOSMsg> packet;
  for (int i = 0; i < 50000; ++i) {
    packet.push_back(i % 4 ? c.makeNotify("V", i * 0.5)
                           : c.makeNotify("S", "entry " + std::to_string(i) + ", a=b"));
    if (packet.size() == 500) c.send(packet), packet.clear();
  }
  barrier(c);
  for (Logger* l : {&plain, &gz}) {
    const int status = l->process->stop(SIGTERM, 15);
    BOOST_TEST(WIFEXITED(status));
    BOOST_TEST(WEXITSTATUS(status) == 0);
  }
  const fs::path gz_folder = dir.path / "LOG_GZ";
  const fs::path gz_file = gz_folder / "LOG_GZ.alog.gz";
  BOOST_TEST_REQUIRE(fs::exists(gz_file));
  BOOST_TEST(!fs::exists(gz_folder / "LOG_GZ.alog"));
  BOOST_TEST(fs::exists(gz_folder / "LOG_GZ.ylog"));  // not compressed
  BOOST_TEST(fs::exists(gz_folder / "LOG_GZ.blog"));
  std::string error;
  const auto text = gunzip(readFile(gz_file), error);
  BOOST_TEST_REQUIRE(text.has_value(), error);
  BOOST_TEST(lines(*text).at(1) == "%% LOG FILE:       ./LOG_GZ/LOG_GZ.alog.gz");
  const std::string plain_text = readFile(dir.path / "LOG_PLAIN" / "LOG_PLAIN.alog");
  BOOST_TEST(fs::file_size(gz_file) * 4 < plain_text.size());
  BOOST_TEST_MESSAGE("alog " << plain_text.size() << " bytes, alog.gz " << fs::file_size(gz_file));
  if (std::system("command -v gzip >/dev/null 2>&1") == 0)
    BOOST_TEST(std::system(("gzip -t '" + gz_file.string() + "'").c_str()) == 0);

  // The same entries, at the same absolute times (each file counts from its own LOGSTART).
  auto traffic = [](const std::string& alog) {
    std::vector<Entry> out;
    for (const Entry& e : entries(alog))
      if (e.var == "V" || e.var == "S") out.push_back(e);
    return out;
  };
  const std::vector<Entry> want = traffic(plain_text), got = traffic(*text);
  BOOST_TEST_REQUIRE(want.size() == 50000u);
  BOOST_TEST_REQUIRE(got.size() == want.size());
  const double plain_start = logStart(plain_text), gz_start = logStart(*text);
  size_t bad = 0;
  for (size_t i = 0; i < want.size(); ++i)
    if (got[i].var != want[i].var || got[i].src != want[i].src || got[i].value != want[i].value ||
        std::fabs((got[i].time + gz_start) - (want[i].time + plain_start)) > 2e-5)
      if (bad++ < 5) BOOST_ERROR("entry " << i << ": " << got[i].var << " " << got[i].value);
  BOOST_TEST(bad == 0u);
}

// A compressed log reaches the disk while pLogger runs, as whole gzip members, so even a
// SIGKILL leaves a valid file with everything up to the last member.
BOOST_AUTO_TEST_CASE(killed_compressing_logger_leaves_valid_gzip) {
  TempDir dir;
  MOOSDBProcess db;
  writeFile(dir.path / "m.moos", "ServerPort = " + std::to_string(db.port()) +
                                     "\nProcessConfig = pLogger\n{\n  File = LOG_KILL\n"
                                     "  FileTimeStamp = false\n  CompressAlogs = true\n"
                                     "  Log = V @ 0\n  Log = PROBE @ 0\n}\n");
  Logger logger(dir, (dir.path / "m.moos").string());
  WireTestClient c(db.port());
  c.handshake("pub");
  BOOST_REQUIRE(waitUntilLogging(c, dir.path, "LOG_KILL"));
  for (int i = 0; i < 1000; ++i) c.notify("V", static_cast<double>(i));
  barrier(c);
  // Written without any shutdown: within about a second (the member interval) plus a tick.
  BOOST_REQUIRE(waitUntilAlogHas(c, dir.path, "LOG_KILL", " " + fixed5(999.0)));
  logger.process->stop(SIGKILL, 15);
  const fs::path file = dir.path / "LOG_KILL" / "LOG_KILL.alog.gz";
  std::string error;
  const auto text = gunzip(readFile(file), error);
  BOOST_TEST_REQUIRE(text.has_value(), error);
  std::vector<std::string> values;
  for (const Entry& e : entries(*text))
    if (e.var == "V") values.push_back(e.value);
  BOOST_TEST_REQUIRE(values.size() == 1000u);
  for (size_t i = 0; i < values.size(); ++i)
    if (values[i] != fixed5(static_cast<double>(i))) {
      BOOST_ERROR("entry " << i << " is " << values[i]);
      break;
    }
}
