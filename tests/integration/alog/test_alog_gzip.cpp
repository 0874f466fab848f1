// Every alog tool reads .alog.gz as it reads .alog: files written by our pLogger's
// CompressAlogs code (one gzip member per chunk) and by `gzip`, and a compressed log cut short,
// which is read up to the cut, named on stderr with where the cut is, and exits non-zero.
#include <boost/test/unit_test.hpp>
#include <fstream>

#include "GzipMember.h"
#include "SyntheticLog.h"
#include "ToolRun.h"

namespace fs = std::filesystem;

namespace {

// The log as pLogger writes it compressed: a gzip member per chunk of whole lines.
std::string asPLoggerMembers(const std::string& log, size_t chunk_bytes) {
  std::string gz;
  size_t at = 0;
  while (at < log.size()) {
    size_t end = std::min(log.size(), at + chunk_bytes);
    end = log.find('\n', end - 1);
    end = end == std::string::npos ? log.size() : end + 1;
    gz += gzipMember(std::string_view(log).substr(at, end - at));
    at = end;
  }
  return gz;
}

struct Logs {
  ScratchDir dir;
  std::string text = syntheticAlog(300);
  Logs() {
    std::ofstream(dir.path / "plain.alog", std::ios::binary) << text;
    std::ofstream(dir.path / "members.alog.gz", std::ios::binary)
        << asPLoggerMembers(text, 64 << 10);
    std::ofstream(dir.path / "tool.alog", std::ios::binary) << text;
    BOOST_REQUIRE(std::system(("gzip -f '" + (dir.path / "tool.alog").string() + "'").c_str()) ==
                  0);
  }
};

// The same command on the plain log and on a compressed copy: "LOG" stands for the file.
void sameOutput(const Logs& logs, const std::string& tool, const std::string& args,
                const std::string& gz) {
  auto with = [&](const std::string& file) {
    std::string out = args;
    out.replace(out.find("LOG"), 3, file);
    return out;
  };
  const ToolResult plain = runTool(tool, with("plain.alog"), logs.dir.path);
  const ToolResult packed = runTool(tool, with(gz), logs.dir.path);
  // Reports that name the file do so with the name given.
  auto renamed = [&](std::string text) {
    for (size_t at = text.find("plain.alog"); at != std::string::npos;
         at = text.find("plain.alog", at + gz.size())) {
      text.replace(at, 10, gz);
    }
    return text;
  };
  BOOST_TEST_CONTEXT(tool << " " << args << " on " << gz) {
    BOOST_TEST(packed.code == plain.code);
    BOOST_TEST(packed.err == renamed(plain.err));
    BOOST_TEST(packed.out == renamed(plain.out));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(plogger_members_and_gzip_files_read_like_the_plain_log) {
  Logs logs;
  BOOST_TEST(fs::file_size(logs.dir.path / "members.alog.gz") < logs.text.size() / 3);
  for (const std::string gz : {"members.alog.gz", "tool.alog.gz"}) {
    sameOutput(logs, "aloggrep", "LOG NAV_X DEPLOY", gz);
    sameOutput(logs, "aloggrep", "LOG NAV_* -s -d -q", gz);
    sameOutput(logs, "alogscan", "LOG -n", gz);
    sameOutput(logs, "alogclip", "LOG 10 20", gz);
    sameOutput(logs, "alogrm", "LOG NAV_Y", gz);
    sameOutput(logs, "alogsort", "LOG -q", gz);
    sameOutput(logs, "aloghelm", "LOG -b --nocolor", gz);
    sameOutput(logs, "alogiter", "LOG", gz);
    sameOutput(logs, "alogmhash", "LOG --all", gz);
    sameOutput(logs, "alogpare", "LOG --markvars=DEPLOY --parevars=NAV_X", gz);
    sameOutput(logs, "alogcd", "LOG -t", gz);
  }
}

BOOST_AUTO_TEST_CASE(files_made_from_a_compressed_log_are_named_after_it) {
  Logs logs;
  BOOST_TEST(runTool("alogsplit", "members.alog.gz", logs.dir.path).code == 0);
  BOOST_TEST(readFile(logs.dir.path / "members_alvtmp" / "DEPLOY.klog").find("uPokeDB") !=
             std::string::npos);
  BOOST_TEST(runTool("alogclip", "tool.alog.gz 10 20 -b --suffix=c", logs.dir.path).code == 0);
  BOOST_TEST(readFile(logs.dir.path / "tool_c.alog") ==
             runTool("alogclip", "plain.alog 10 20", logs.dir.path).out);
}

BOOST_AUTO_TEST_CASE(a_compressed_log_cut_short_is_read_up_to_the_cut) {
  Logs logs;
  const std::string gz = readFile(logs.dir.path / "members.alog.gz");
  const size_t cut = gz.size() / 2;
  std::ofstream(logs.dir.path / "cut.alog.gz", std::ios::binary) << gz.substr(0, cut);
  const ToolResult r = runTool("aloggrep", "cut.alog.gz NAV_X --v", logs.dir.path);
  BOOST_TEST(r.code == 1);
  // Where the data stops, in the compressed file, and the line that is cut.
  BOOST_TEST(r.err.find("gzip data cut short") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("ends at byte " + std::to_string(cut)) != std::string::npos, r.err);
  BOOST_TEST(r.err.find("first bad line") != std::string::npos, r.err);
  // Everything before the cut was read: a good part of the full log's NAV_X values.
  const ToolResult whole = runTool("aloggrep", "plain.alog NAV_X --v", logs.dir.path);
  BOOST_TEST(r.out.size() > whole.out.size() / 3);
  BOOST_TEST(whole.out.compare(0, r.out.size(), r.out) == 0);
}

BOOST_AUTO_TEST_CASE(damaged_compressed_data_is_reported) {
  Logs logs;
  std::string gz = readFile(logs.dir.path / "tool.alog.gz");
  for (size_t i = gz.size() / 2; i < gz.size() / 2 + 64; ++i) gz[i] = static_cast<char>(~gz[i]);
  std::ofstream(logs.dir.path / "bad.alog.gz", std::ios::binary) << gz;
  const ToolResult r = runTool("alogscan", "bad.alog.gz -n", logs.dir.path);
  BOOST_TEST(r.code == 1);
  BOOST_TEST(r.err.find("corrupt gzip data") != std::string::npos, r.err);
}
