#include "DomainStrings.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t end = s.find(sep, start);
    out.push_back(
        trim(s.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

bool toNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

// Splits "kind @ a:1,b:2" into the kind (discrete or native) and its fields, each field
// already split at ':' with the variable resolved.
struct Spec {
  bool native = false;
  std::vector<int> var;
  std::vector<std::vector<double>> vals;
};

bool parseSpec(const std::string& str, const IvPDomain& domain, size_t nvals, Spec& spec,
               std::string& error) {
  size_t at = str.find('@');
  if (at == std::string::npos) {
    error = "expected 'discrete @ ...' or 'native @ ...' in '" + str + "'";
    return false;
  }
  std::string kind = trim(str.substr(0, at));
  std::transform(kind.begin(), kind.end(), kind.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (kind != "discrete" && kind != "native") {
    error = "unknown kind '" + kind + "' (expected discrete or native)";
    return false;
  }
  spec.native = kind == "native";
  std::string body = trim(str.substr(at + 1));
  if (body.empty()) {
    error = "no variables in '" + str + "'";
    return false;
  }
  for (const std::string& field : split(body, ',')) {
    std::vector<std::string> parts = split(field, ':');
    if (parts.size() != nvals + 1) {
      error = "field '" + field + "' should be name" + (nvals == 1 ? ":value" : ":low:high");
      return false;
    }
    int v = domain.getIndex(parts[0]);
    if (v < 0) {
      error = "unknown variable '" + parts[0] + "'";
      return false;
    }
    if (std::find(spec.var.begin(), spec.var.end(), v) != spec.var.end()) {
      error = "variable '" + parts[0] + "' given twice";
      return false;
    }
    std::vector<double> vals;
    for (size_t i = 1; i < parts.size(); ++i) {
      double x = 0;
      if (!toNumber(parts[i], x)) {
        error = "bad number '" + parts[i] + "' for " + parts[0];
        return false;
      }
      vals.push_back(x);
    }
    spec.var.push_back(v);
    spec.vals.push_back(vals);
  }
  return true;
}

}  // namespace

bool stringToPieceShape(const std::string& str, const IvPDomain& domain, IvPBox& shape,
                        std::string& error) {
  Spec spec;
  if (!parseSpec(str, domain, 1, spec, error)) return false;
  shape = IvPBox(static_cast<int>(domain.size()));
  for (unsigned int d = 0; d < domain.size(); ++d)
    shape.setPTS(d, 0, static_cast<int>(domain.getVarPoints(d)) - 1);
  for (size_t i = 0; i < spec.var.size(); ++i) {
    const int d = spec.var[i];
    double len = spec.vals[i][0];
    if (spec.native) {
      double delta = domain.getVarDelta(d);
      len = delta > 0 ? std::floor(len / delta + 0.5 + 1e-9) : 1;
    } else if (len != std::floor(len)) {
      error = "discrete length for " + domain.getVarName(d) + " must be a whole number";
      return false;
    }
    if (len < 1 && !spec.native) {
      error = "piece length for " + domain.getVarName(d) + " must be at least 1";
      return false;
    }
    len = std::clamp(len, 1.0, static_cast<double>(domain.getVarPoints(d)));
    shape.setPTS(d, 0, static_cast<int>(len) - 1);
  }
  return true;
}

bool stringToPoint(const std::string& str, const IvPDomain& domain, IvPBox& point,
                   std::string& error) {
  Spec spec;
  if (!parseSpec(str, domain, 1, spec, error)) return false;
  if (spec.var.size() != domain.size()) {
    error = "a point needs a value for every domain variable";
    return false;
  }
  point = IvPBox(static_cast<int>(domain.size()));
  for (size_t i = 0; i < spec.var.size(); ++i) {
    const int d = spec.var[i];
    double x = spec.vals[i][0];
    int idx = 0;
    if (spec.native) {
      idx = static_cast<int>(domain.getDiscreteVal(d, x, 1));
    } else {
      if (x != std::floor(x) || x < 0 || x >= domain.getVarPoints(d)) {
        error = "index for " + domain.getVarName(d) + " out of range";
        return false;
      }
      idx = static_cast<int>(x);
    }
    point.setPTS(d, idx, idx);
  }
  return true;
}

bool stringToRegion(const std::string& str, const IvPDomain& domain, IvPBox& region,
                    std::string& error) {
  Spec spec;
  if (!parseSpec(str, domain, 2, spec, error)) return false;
  region = IvPBox(static_cast<int>(domain.size()));
  for (unsigned int d = 0; d < domain.size(); ++d)
    region.setPTS(d, 0, static_cast<int>(domain.getVarPoints(d)) - 1);
  for (size_t i = 0; i < spec.var.size(); ++i) {
    const int d = spec.var[i];
    const double top = domain.getVarPoints(d) - 1;
    double lo = spec.vals[i][0], hi = spec.vals[i][1];
    if (spec.native) {
      double delta = domain.getVarDelta(d);
      double low = domain.getVarLow(d);
      if (delta > 0) {
        lo = std::ceil((lo - low) / delta - 1e-9);
        hi = std::floor((hi - low) / delta + 1e-9);
      } else {
        lo = lo <= low ? 0 : 1;
        hi = hi >= low ? 0 : -1;
      }
    } else {
      lo = std::ceil(lo);
      hi = std::floor(hi);
    }
    lo = std::max(lo, 0.0);
    hi = std::min(hi, top);
    if (lo > hi) {
      error = "region is empty on " + domain.getVarName(d);
      return false;
    }
    region.setPTS(d, static_cast<int>(lo), static_cast<int>(hi));
  }
  return true;
}
