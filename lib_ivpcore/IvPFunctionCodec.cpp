#include "IvPFunctionCodec.h"

#include <memory>

#include "IvPDomainCodec.h"
#include "NumberText.h"

namespace {

const char* const kTag = "ivpf1";

// The context is free text, so the field separator and the escape character are
// percent-encoded, as are control characters (postings are single-line).
std::string escapeContext(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (c == '|' || c == '%' || c < 0x20 || c == 0x7f) {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

bool unescapeContext(const std::string& s, std::string& out) {
  out.clear();
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return false;
    auto nib = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      return -1;
    };
    int hi = nib(s[i + 1]), lo = nib(s[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return true;
}

bool takeField(const std::string& field, const std::string& key, std::string& value) {
  if (field.compare(0, key.size() + 1, key + "=") != 0) return false;
  value = field.substr(key.size() + 1);
  return true;
}

}  // namespace

std::string IvPFunctionToString(const IvPFunction& ipf) {
  const PDMap& map = *ipf.getPDMap();
  const int dim = map.getDim();
  std::string out = kTag;
  out += "|pwt=" + numberToText(ipf.getPWT());
  out += "|ctx=" + escapeContext(ipf.getContextStr());
  out += "|dom=" + IvPDomainToString(map.getDomain());
  out += "|pcs=" + std::to_string(map.size());
  for (int i = 0; i < map.size(); ++i) {
    const IvPBox& b = map.bx(i);
    out += '|';
    for (int d = 0; d < dim; ++d) {
      if (d) out += ',';
      out += std::to_string(b.pt(d, 0)) + ',' + std::to_string(b.pt(d, 1));
    }
    out += ';';
    for (int w = 0; w <= dim; ++w) {
      if (w) out += ',';
      out += numberToText(b.wt(w));
    }
  }
  return out;
}

IvPFunction* StringToIvPFunction(const std::string& str, std::string& error) {
  std::vector<std::string> fields = splitText(str, '|');
  if (fields.size() < 5 || fields[0] != kTag) {
    error = "not an IvP function string (expected it to start with 'ivpf1|')";
    return nullptr;
  }
  std::string pwt_s, ctx_s, dom_s, pcs_s;
  if (!takeField(fields[1], "pwt", pwt_s) || !takeField(fields[2], "ctx", ctx_s) ||
      !takeField(fields[3], "dom", dom_s) || !takeField(fields[4], "pcs", pcs_s)) {
    error = "header fields must be pwt=, ctx=, dom=, pcs= in that order";
    return nullptr;
  }
  double pwt = 0;
  if (!textToNumber(pwt_s, pwt)) {
    error = "bad priority weight '" + pwt_s + "'";
    return nullptr;
  }
  std::string context;
  if (!unescapeContext(ctx_s, context)) {
    error = "bad %-escape in context '" + ctx_s + "'";
    return nullptr;
  }
  IvPDomain domain;
  if (!StringToIvPDomain(dom_s, domain, error)) return nullptr;
  int pieces = 0;
  if (!textToInt(pcs_s, pieces) || pieces < 0 || static_cast<size_t>(pieces) != fields.size() - 5) {
    error = "piece count '" + pcs_s + "' does not match the " + std::to_string(fields.size() - 5) +
            " pieces present";
    return nullptr;
  }
  const int dim = static_cast<int>(domain.size());
  auto map = std::make_unique<PDMap>(domain);
  map->reserve(pieces);
  for (int i = 0; i < pieces; ++i) {
    const std::string& text = fields[5 + i];
    const std::string where = "piece " + std::to_string(i) + " '" + text + "': ";
    size_t semi = text.find(';');
    if (semi == std::string::npos) {
      error = where + "missing ';' between bounds and weights";
      return nullptr;
    }
    std::vector<std::string> bounds = splitText(text.substr(0, semi), ',');
    std::vector<std::string> wts = splitText(text.substr(semi + 1), ',');
    if (static_cast<int>(bounds.size()) != 2 * dim || static_cast<int>(wts.size()) != dim + 1) {
      error = where + "expected " + std::to_string(2 * dim) + " bounds and " +
              std::to_string(dim + 1) + " weights";
      return nullptr;
    }
    IvPBox box(dim);
    for (int d = 0; d < dim; ++d) {
      int lo = 0, hi = 0;
      if (!textToInt(bounds[2 * d], lo) || !textToInt(bounds[2 * d + 1], hi) || lo < 0 || lo > hi ||
          hi >= static_cast<int>(domain.getVarPoints(d))) {
        error = where + "bad bounds on " + domain.getVarName(d);
        return nullptr;
      }
      box.setPTS(d, lo, hi);
    }
    for (int w = 0; w <= dim; ++w) {
      double v = 0;
      if (!textToNumber(wts[w], v)) {
        error = where + "bad weight '" + wts[w] + "'";
        return nullptr;
      }
      box.setWT(w, v);
    }
    map->addBox(std::move(box));
  }
  map->updateGrid();
  auto* ipf = new IvPFunction(map.release());
  ipf->setPWT(pwt);
  ipf->setContextStr(context);
  return ipf;
}
