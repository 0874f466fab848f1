// Every line of logs written by the original pLogger, re-rendered by our formatter, must
// come out byte for byte the same: the header from its LOGSTART and path, each entry from
// its parsed columns (as a double when the value is a 5-decimal number, else a string).
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "AlogFormat.h"
#include "AlogReader.h"

namespace {

std::filesystem::path fixture(const char* relative) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  return std::filesystem::path(shared ? shared : "") / "fixtures/logs" / relative;
}

void checkLog(const std::filesystem::path& path) {
  setenv("TZ", "UTC", 1);
  AlogReader reader;
  BOOST_REQUIRE_MESSAGE(reader.open(path.string()), reader.error());
  const std::regex double_value(R"(-?[0-9]+\.[0-9]{5})");
  std::string header_text, file_path, rendered;
  AlogEntry e;
  AlogLineKind kind;
  uint64_t entries = 0, mismatches = 0;
  while (reader.next(e, kind)) {
    if (kind == AlogLineKind::Comment) {
      header_text.append(e.line).push_back('\n');
      if (e.line.rfind("%% LOG FILE:", 0) == 0) file_path = std::string(e.line.substr(19));
      continue;
    }
    BOOST_REQUIRE(kind == AlogLineKind::Entry);
    ++entries;
    rendered.clear();
    const std::string value(trimmedValue(e));
    const std::string var(e.var), src(e.src);
    // A double renders padded to 12; a string value that looks like one would not be.
    if (std::regex_match(value, double_value) && e.value.size() >= 13) {
      appendAlogEntry(rendered, e.timestamp, var, src, std::stod(value));
    } else {
      appendAlogEntry(rendered, e.timestamp, var, src, value);
    }
    if (rendered != std::string(e.line) + "\n" && ++mismatches <= 5) {
      BOOST_ERROR("line " << reader.lineNumber() << ":\n  ours: " << rendered
                          << "  file: " << e.line);
    }
  }
  BOOST_TEST(mismatches == 0u);
  BOOST_TEST(entries > 10000u);
  BOOST_TEST(reader.firstBadLine() == 0u);
  std::string header;
  appendAlogHeader(header, {file_path, *reader.logStart(), false});
  BOOST_TEST(header == header_text);
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_warp10) { checkLog(fixture("alpha_warp10/alpha_warp10.alog")); }

BOOST_AUTO_TEST_CASE(alpha_early_return) {
  checkLog(fixture("alpha_early_return/alpha_warp40_early_return.alog"));
}
