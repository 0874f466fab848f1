#include "IvPDomainCodec.h"

#include "NumberText.h"

std::string IvPDomainToString(const IvPDomain& domain) {
  std::string out;
  for (unsigned int i = 0; i < domain.size(); ++i) {
    if (i) out += ':';
    out += domain.getVarName(i) + ',' + numberToText(domain.getVarLow(i)) + ',' +
           numberToText(domain.getVarHigh(i)) + ',' + std::to_string(domain.getVarPoints(i));
    if (domain.getVarOptional(i)) out += ",opt";
  }
  return out;
}

bool StringToIvPDomain(const std::string& str, IvPDomain& domain, std::string& error) {
  domain.clear();
  if (str.empty()) {
    error = "empty domain string";
    return false;
  }
  size_t start = 0;
  while (start <= str.size()) {
    size_t end = str.find(':', start);
    if (end == std::string::npos) end = str.size();
    const std::string group = str.substr(start, end - start);
    std::vector<std::string> f = splitText(group, ',');
    double low = 0, high = 0, points = 0;
    bool ok = (f.size() == 4 || (f.size() == 5 && f[4] == "opt")) && textToNumber(f[1], low) &&
              textToNumber(f[2], high) && textToNumber(f[3], points) && points >= 1 &&
              points <= 4e9 && points == static_cast<double>(static_cast<unsigned int>(points));
    if (!ok ||
        !domain.addDomain(f[0], low, high, static_cast<unsigned int>(points), f.size() == 5)) {
      error = "bad domain variable '" + group + "' (expected name,low,high,points[,opt])";
      domain.clear();
      return false;
    }
    start = end + 1;
  }
  return true;
}
