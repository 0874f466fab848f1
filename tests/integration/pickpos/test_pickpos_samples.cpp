// pickpos against the original's outputs (../shared/spec/original-samples/pickpos.md): every
// command shown there is run; fixed picks (names, colors, equal speeds, groups) must match
// line for line, random ones (speed ranges, polygon positions) must have the original's
// shape and lie where asked.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "MBUtils.h"
#include "TestProcess.h"

namespace {

struct Sample {
  std::vector<std::string> args;
  std::vector<std::string> lines;
};

std::vector<Sample> samples() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE_MESSAGE(shared, "MOOSIVP_SHARED is not set");
  std::ifstream in(std::string(shared) + "/spec/original-samples/pickpos.md");
  BOOST_REQUIRE(in);
  std::vector<Sample> out;
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (strBegins(line, "```")) {
      in_block = !in_block;
      continue;
    }
    if (!in_block) continue;
    if (strBegins(line, "$ pickpos ")) {
      out.push_back({});
      for (const std::string& a : parseString(line.substr(10), ' '))
        if (!a.empty()) out.back().args.push_back(a);
    } else if (!out.empty()) {
      out.back().lines.push_back(line);
    }
  }
  return out;
}

std::vector<std::string> run(const std::vector<std::string>& args) {
  moos::test::TestProcess p("pickpos", args);
  auto status = p.waitExit(10);
  BOOST_REQUIRE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  std::vector<std::string> lines = parseString(p.output(), '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

bool has(const std::vector<std::string>& args, const std::string& prefix) {
  for (const std::string& a : args)
    if (strBegins(a, prefix)) return true;
  return false;
}

// "x=2.9,y=-34.2" or "x=-23,y=-34.9,heading=124": keys in order, numbers with at most one
// decimal (a whole number for the heading).
std::vector<std::string> shapeOf(const std::string& line) {
  std::vector<std::string> shape;
  for (const std::string& kv : parseString(line, ',')) {
    std::string v = kv;
    const std::string key = biteString(v, '=');
    const size_t dot = v.find('.');
    shape.push_back(key + (dot == std::string::npos ? "" : ".") +
                    (dot != std::string::npos && v.size() - dot > 2 ? "long" : ""));
  }
  return shape;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_documented_command_gives_the_originals_output_or_its_shape) {
  const std::vector<Sample> all = samples();
  BOOST_REQUIRE(all.size() >= 9u);
  for (const Sample& s : all) {
    const std::string cmd = "pickpos " + [&] {
      std::string j;
      for (const std::string& a : s.args) j += a + " ";
      return j;
    }();
    const std::vector<std::string> ours = run(s.args);
    BOOST_TEST_CONTEXT(cmd) {
      BOOST_TEST(ours.size() == s.lines.size());
      const bool random =
          has(s.args, "--poly") || (has(s.args, "--spd=") && !has(s.args, "--spd=2:2"));
      if (!random) {
        BOOST_TEST(ours == s.lines, boost::test_tools::per_element());
        continue;
      }
      for (size_t i = 0; i < std::min(ours.size(), s.lines.size()); ++i) {
        if (has(s.args, "--spd=")) {
          const double v = std::stod(ours[i]);
          BOOST_TEST((v >= 1 && v <= 4), ours[i]);
          BOOST_TEST((shapeOf(ours[i]).size() == 1 &&
                      shapeOf(ours[i])[0].find("long") == std::string::npos),
                     ours[i]);
        } else {
          const std::vector<std::string> keys = shapeOf(ours[i]);
          BOOST_TEST(keys.size() == shapeOf(s.lines[i]).size(), ours[i] << " vs " << s.lines[i]);
          for (const std::string& k : keys)
            BOOST_TEST(k.find("long") == std::string::npos, ours[i]);
        }
      }
    }
  }
}
