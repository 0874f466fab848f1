#include "IvPFunctionCodec.h"

#include <cstdio>
#include <memory>

#include "MBUtils.h"
#include "NumberText.h"

namespace {

// A coefficient that is not zero but rounds to 0.0000 is written "0.0000" (or "-0.0000"),
// apart from an exact zero ("0"). It is read back as this much, with its sign, so that
// writing it again gives the same text.
constexpr double kBelowResolution = 1e-5;

// Four decimals; trailing zeros go unless nothing but zeros is left, and the point stays:
// 2.5 -> "2.5", 100 -> "100.", 0 -> "0", 1e-6 -> "0.0000".
std::string coefficientText(double value) {
  if (value == 0) return "0";
  char buf[400];
  std::snprintf(buf, sizeof(buf), "%.4f", value);
  std::string text = buf;
  if (text.find_first_of("123456789") != std::string::npos)
    text.erase(text.find_last_not_of('0') + 1);
  return text;
}

bool textToCoefficient(const std::string& text, double& value) {
  if (!textToNumber(text, value)) return false;
  if (value == 0 && text != "0") value = text[0] == '-' ? -kBelowResolution : kBelowResolution;
  return true;
}

std::string domainText(const IvPDomain& domain) {
  std::string out;
  for (unsigned int i = 0; i < domain.size(); ++i) {
    if (i) out += ':';
    out += domain.getVarName(i) + ';' + numberToText(domain.getVarLow(i)) + ';' +
           numberToText(domain.getVarHigh(i)) + ';' + std::to_string(domain.getVarPoints(i));
  }
  return out;
}

bool textToDomain(const std::string& text, IvPDomain& domain, std::string& error) {
  for (const std::string& group : splitText(text, ':')) {
    std::vector<std::string> f = splitText(group, ';');
    double low = 0, high = 0, points = 0;
    bool ok = f.size() == 4 && textToNumber(f[1], low) && textToNumber(f[2], high) &&
              textToNumber(f[3], points) && points >= 1 && points <= 4e9 &&
              points == static_cast<double>(static_cast<unsigned int>(points));
    if (!ok || !domain.addDomain(f[0], low, high, static_cast<unsigned int>(points))) {
      error = "bad domain variable '" + group + "' (expected name;low;high;points)";
      return false;
    }
  }
  return true;
}

// The fields after the context, with a cursor that names what it expected on failure.
struct Fields {
  std::vector<std::string> items;
  size_t at = 0;
  std::string& error;

  bool take(std::string& out, const char* what) {
    if (at >= items.size()) {
      error = std::string("ends before ") + what;
      return false;
    }
    out = items[at++];
    return true;
  }
  bool takeInt(int& out, const char* what) {
    std::string text;
    if (!take(text, what)) return false;
    if (textToInt(text, out)) return true;
    error = std::string("bad ") + what + " '" + text + "'";
    return false;
  }
  bool expect(const char* tag) {
    std::string text;
    if (!take(text, tag)) return false;
    if (text == tag) return true;
    error = std::string("expected section '") + tag + "', found '" + text + "'";
    return false;
  }
};

}  // namespace

std::string IvPFunctionToString(const IvPFunction& ipf) {
  const PDMap& map = *ipf.getPDMap();
  const IvPDomain& domain = map.getDomain();
  const int dim = map.getDim();
  const std::string context = ipf.getContextStr();
  std::string out = "H," + std::to_string(context.size()) + ',' + context + ',' +
                    std::to_string(dim) + ',' + std::to_string(map.size()) + ",1," +
                    doubleToStringX(ipf.getPWT(), 5) + ",D," + domainText(domain) + ",G";
  const std::vector<int>& grid = map.getGridElement();
  for (int d = 0; d < dim; ++d) {
    const int upper = grid.empty() ? static_cast<int>(domain.getVarPoints(d)) - 1 : grid[d];
    out += ',' + std::to_string(upper);
  }
  out += ",F";
  for (const IvPBox& b : map.boxes()) {
    for (int d = 0; d < dim; ++d)
      out += ',' + std::to_string(b.pt(d, 0)) + ',' + std::to_string(b.pt(d, 1));
    for (int w = 0; w <= dim; ++w) out += ',' + coefficientText(b.wt(w));
  }
  return out;
}

IvPFunction* StringToIvPFunction(const std::string& str, std::string& error) {
  // The context is length-prefixed (it may hold commas), so it is cut out by count.
  const size_t len_end = str.find(',', 2);
  int context_len = -1;
  if (str.compare(0, 2, "H,") != 0 || len_end == std::string::npos ||
      !textToInt(str.substr(2, len_end - 2), context_len) || context_len < 0 ||
      len_end + 1 + context_len >= str.size() || str[len_end + 1 + context_len] != ',') {
    error = "not an IvP function string (expected 'H,<context length>,<context>,...')";
    return nullptr;
  }
  const std::string context = str.substr(len_end + 1, context_len);
  Fields f{splitText(str.substr(len_end + 2 + context_len), ','), 0, error};

  int dim = 0, pieces = 0, degree = 0;
  std::string pwt_text, domain_text;
  double pwt = 0;
  if (!f.takeInt(dim, "dimension") || !f.takeInt(pieces, "piece count") ||
      !f.takeInt(degree, "degree") || !f.take(pwt_text, "priority weight"))
    return nullptr;
  if (degree != 1) {
    error = "degree " + std::to_string(degree) + " is not supported (only 1, linear pieces)";
    return nullptr;
  }
  if (!textToNumber(pwt_text, pwt)) {
    error = "bad priority weight '" + pwt_text + "'";
    return nullptr;
  }
  IvPDomain domain;
  if (!f.expect("D") || !f.take(domain_text, "domain") || !textToDomain(domain_text, domain, error))
    return nullptr;
  if (dim < 1 || static_cast<int>(domain.size()) != dim) {
    error = "dimension " + std::to_string(dim) + " but the domain has " +
            std::to_string(domain.size()) + " variables";
    return nullptr;
  }
  if (!f.expect("G")) return nullptr;
  std::vector<int> grid(dim);
  bool whole_domain = true;
  for (int d = 0; d < dim; ++d) {
    if (!f.takeInt(grid[d], "grid element bound")) return nullptr;
    const int top = static_cast<int>(domain.getVarPoints(d)) - 1;
    if (grid[d] < 0 || grid[d] > top) {
      error = "grid element bound " + std::to_string(grid[d]) + " outside " + domain.getVarName(d);
      return nullptr;
    }
    whole_domain = whole_domain && grid[d] == top;
  }
  if (!f.expect("F")) return nullptr;
  const size_t per_piece = 3 * static_cast<size_t>(dim) + 1;
  if (pieces < 0 || f.items.size() - f.at != per_piece * static_cast<size_t>(pieces)) {
    error = "piece count " + std::to_string(pieces) + " does not match the " +
            std::to_string(f.items.size() - f.at) + " numbers after 'F' (" +
            std::to_string(per_piece) + " per piece)";
    return nullptr;
  }

  auto map = std::make_unique<PDMap>(domain);
  map->reserve(pieces);
  if (!whole_domain) map->setGridElement(grid);
  for (int i = 0; i < pieces; ++i) {
    const std::string where = "piece " + std::to_string(i) + ": ";
    IvPBox box(dim);
    for (int d = 0; d < dim; ++d) {
      int lo = 0, hi = 0;
      if (!textToInt(f.items[f.at], lo) || !textToInt(f.items[f.at + 1], hi) || lo < 0 || lo > hi ||
          hi >= static_cast<int>(domain.getVarPoints(d))) {
        error = where + "bad bounds '" + f.items[f.at] + "," + f.items[f.at + 1] + "' on " +
                domain.getVarName(d);
        return nullptr;
      }
      box.setPTS(d, lo, hi);
      f.at += 2;
    }
    for (int w = 0; w <= dim; ++w) {
      double v = 0;
      if (!textToCoefficient(f.items[f.at], v)) {
        error = where + "bad coefficient '" + f.items[f.at] + "'";
        return nullptr;
      }
      box.setWT(w, v);
      ++f.at;
    }
    map->addBox(std::move(box));
  }
  map->updateGrid();
  auto* ipf = new IvPFunction(map.release());
  ipf->setPWT(pwt);
  ipf->setContextStr(context);
  return ipf;
}
