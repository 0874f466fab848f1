// Every BHV_IPF in the original's fixture logs (../shared/fixtures/logs/*/*.alog[.gz]):
// joined from its packets, decoded, written again byte for byte and cut into the same
// packets; and, solved together per helm iteration, the decoded functions agree with the
// decision the original's helm posted in that iteration.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "GzipMember.h"
#include "IvPDomainCodec.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"
#include "IvPProblem.h"

namespace fs = std::filesystem;

namespace {

struct Post {
  std::string helm, var, value;  // helm: the posting app (a log may hold a standby helm's)
};

std::vector<fs::path> fixtureLogs() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  std::vector<fs::path> logs;
  for (const auto& dir : fs::directory_iterator(fs::path(shared) / "fixtures" / "logs")) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      const std::string name = f.path().filename().string();
      if (name.ends_with(".alog") || name.ends_with(".alog.gz")) logs.push_back(f.path());
    }
  }
  std::sort(logs.begin(), logs.end());
  return logs;
}

// The helm's posts of one log, in file order: variable and value (the text after the
// source column, without the blank pLogger ends each line with).
std::vector<Post> helmPosts(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (path.extension() == ".gz") {
    std::string error;
    auto plain = gunzip(text, error);
    BOOST_REQUIRE_MESSAGE(plain, path.string() + ": " + error);
    text = std::move(*plain);
  }
  std::vector<Post> posts;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream ls(line);
    std::string time, var, src;
    ls >> time >> var >> src;
    if (src.rfind("pHelmIvP", 0) != 0) continue;
    if (var != "BHV_IPF" && var != "IVPHELM_SUMMARY" && var != "IVPHELM_DOMAIN") continue;
    std::string value;
    std::getline(ls, value);
    value.erase(0, value.find_first_not_of(' '));
    value.erase(value.find_last_not_of(" \r") + 1);
    posts.push_back({src.substr(0, src.find(':')), var, value});
  }
  return posts;
}

// The posts of each helm in the log.
std::map<std::string, std::vector<Post>> postsByHelm(const fs::path& path) {
  std::map<std::string, std::vector<Post>> helms;
  for (Post& p : helmPosts(path)) helms[p.helm].push_back(std::move(p));
  return helms;
}

// "name^iteration" -> iteration
unsigned long idIteration(const std::string& id) {
  return std::strtoul(id.substr(id.rfind('^') + 1).c_str(), nullptr, 10);
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_fixture_function_decodes_and_is_written_back_the_same) {
  size_t functions = 0, multi_packet = 0;
  for (const fs::path& log : fixtureLogs())
    for (const auto& [helm, posts] : postsByHelm(log)) {
      IvPFunctionPacketJoiner joiner;
      std::map<std::string, std::vector<std::string>> packets;  // id -> by index
      std::set<std::string> ids, completed;
      for (const Post& p : posts) {
        if (p.var != "BHV_IPF") continue;
        std::string id, encoded, error;
        // The packets as the original posted them, for comparing our cut.
        const size_t c1 = p.value.find(',', 2), c2 = p.value.find(',', c1 + 1);
        const size_t c3 = p.value.find(',', c2 + 1);
        const std::string pid = p.value.substr(2, c1 - 2);
        const size_t count = std::stoul(p.value.substr(c1 + 1, c2 - c1 - 1));
        const size_t index = std::stoul(p.value.substr(c2 + 1, c3 - c2 - 1));
        packets[pid].resize(count);
        packets[pid][index - 1] = p.value;
        ids.insert(pid);

        const bool complete = joiner.add(p.value, id, encoded, error);
        BOOST_REQUIRE_MESSAGE(error.empty(), log.string() + ": " + error);
        if (!complete) continue;
        ++functions;
        std::unique_ptr<IvPFunction> f(StringToIvPFunction(encoded, error));
        BOOST_REQUIRE_MESSAGE(f, log.string() + ": " + id + ": " + error);
        BOOST_REQUIRE_EQUAL(IvPFunctionToString(*f), encoded);
        BOOST_REQUIRE(IvPFunctionPackets(encoded, id) == packets[id]);
        multi_packet += packets[id].size() > 1 ? 1 : 0;
        // The original's context is "<iteration>:<behavior>" for the id "<behavior>^<iteration>".
        const size_t caret = id.rfind('^');
        BOOST_REQUIRE_EQUAL(f->getContextStr(), id.substr(caret + 1) + ":" + id.substr(0, caret));
        std::string why;
        BOOST_REQUIRE_MESSAGE(f->getPDMap()->checkCoverage(why), id + ": " + why);
        packets.erase(id);
        completed.insert(id);
      }
      // The log repeats some packets after their function is complete; those stay pending.
      BOOST_CHECK_MESSAGE(ids == completed, log.string() + ": a function is missing packets");
    }
  BOOST_TEST_MESSAGE(functions << " functions, " << multi_packet << " in several packets");
  BOOST_CHECK_GT(functions, 40000u);
  BOOST_CHECK_GT(multi_packet, 1000u);
}

BOOST_AUTO_TEST_CASE(decoded_functions_give_the_originals_decisions) {
  size_t checked = 0;
  for (const fs::path& log : fixtureLogs())
    for (const auto& [helm, posts] : postsByHelm(log)) {
      IvPDomain domain;
      IvPFunctionPacketJoiner joiner;
      std::map<unsigned long, std::vector<std::shared_ptr<IvPFunction>>> by_iteration;
      std::map<unsigned long, std::string> summaries;
      for (const Post& p : posts) {
        std::string id, encoded, error;
        if (p.var == "IVPHELM_DOMAIN" && domain.size() == 0) {
          BOOST_REQUIRE(StringToIvPDomain(p.value, domain, error));
        } else if (p.var == "IVPHELM_SUMMARY") {
          summaries[std::strtoul(p.value.c_str() + 5, nullptr, 10)] = p.value;
        } else if (p.var == "BHV_IPF" && joiner.add(p.value, id, encoded, error)) {
          auto& list = by_iteration[idIteration(id)];
          std::shared_ptr<IvPFunction> f(StringToIvPFunction(encoded, error));
          // The log repeats some posts: each function counts once.
          const bool seen = std::any_of(list.begin(), list.end(), [&](const auto& g) {
            return g->getContextStr() == f->getContextStr();
          });
          if (!seen) list.push_back(f);
        }
      }
      if (domain.size() == 0) continue;
      // The decision journals as one group of var= fields; it is known from the first one on,
      // as long as no iteration's summary is missing from the log.
      std::map<std::string, double> decision;
      size_t ofnum = 0;
      bool known = false, valid = false;
      unsigned long prev = 0;
      for (const auto& [iter, summary] : summaries) {
        if (iter != prev + 1) known = false;
        prev = iter;
        std::map<std::string, double> vars;
        bool any = false, balked = false;
        std::istringstream fields(summary);
        std::string field;
        while (std::getline(fields, field, ',')) {
          if (field.rfind("ofnum=", 0) == 0) ofnum = std::strtoul(field.c_str() + 6, nullptr, 10);
          if (field.rfind("var=", 0) != 0) continue;
          any = true;
          const std::string name = field.substr(4, field.find(':') - 4);
          const std::string value = field.substr(field.find(':') + 1);
          balked = balked || value == "varbalk";
          vars[name] = std::atof(value.c_str());
        }
        if (any) {
          decision = vars;
          known = true;
          valid = !balked && vars.size() == domain.size();
        }
        auto fns = by_iteration.find(iter);
        // Only iterations whose every function is in the log (pLogger misses a few at first).
        if (!known || !valid || fns == by_iteration.end() || fns->second.size() != ofnum) continue;

        IvPProblem problem(domain);
        double tolerance = 0;
        for (const auto& f : fns->second) {
          BOOST_REQUIRE_MESSAGE(problem.addOF(f.get()), problem.getError());
          // Coefficients are rounded to 4 decimals and weights to 5: what that can move a
          // function's value by anywhere, in both directions.
          double index_sum = 1;
          for (unsigned int d = 0; d < f->getDomain().size(); ++d)
            index_sum += f->getDomain().getVarPoints(d) - 1;
          const double span =
              std::max(std::fabs(f->getPDMap()->getMaxWT()), std::fabs(f->getPDMap()->getMinWT()));
          tolerance += 2 * (f->getPWT() * 5e-5 * index_sum + 5e-6 * span);
        }
        BOOST_REQUIRE_MESSAGE(problem.solve(), log.string()
                                                   << " " << helm << " iteration " << iter);
        double at_original = 0;
        for (const auto& f : fns->second) {
          std::vector<double> point;
          for (unsigned int d = 0; d < f->getDomain().size(); ++d)
            point.push_back(decision[f->getDomain().getVarName(d)]);
          double v = 0;
          BOOST_REQUIRE(f->evalPoint(point, v));
          at_original += f->getPWT() * v;
        }
        BOOST_REQUIRE_MESSAGE(problem.getResultVal() - at_original <= tolerance,
                              log.string() << " " << helm << " iteration " << iter << ": optimum "
                                           << problem.getResultVal() << ", at the original's "
                                           << "decision " << at_original);
        ++checked;
      }
    }
  BOOST_TEST_MESSAGE(checked << " helm iterations agree with the original's decision");
  BOOST_CHECK_GT(checked, 20000u);
}
