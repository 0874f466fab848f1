#include "PageMessage.h"

#include <boost/json.hpp>

std::optional<PageMessage> parsePageMessage(const std::string& text) {
  boost::system::error_code ec;
  boost::json::value v = boost::json::parse(text, ec);
  if (ec || !v.is_object()) return std::nullopt;
  PageMessage out;
  for (const auto& [key, val] : v.as_object()) {
    std::string k(key);
    if (val.is_string())
      out[k] = std::string(val.as_string());
    else if (val.is_int64())
      out[k] = std::to_string(val.as_int64());
    else if (val.is_uint64())
      out[k] = std::to_string(val.as_uint64());
    else if (val.is_double())
      out[k] = boost::json::serialize(val);
    else if (val.is_bool())
      out[k] = val.as_bool() ? "true" : "false";
    else if (val.is_null())
      out[k] = "";
    else
      return std::nullopt;
  }
  return out;
}

std::optional<double> pageNumber(const PageMessage& m, const std::string& name) {
  auto it = m.find(name);
  if (it == m.end() || it->second.empty()) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0') return std::nullopt;
  return d;
}

std::string pageText(const PageMessage& m, const std::string& name) {
  auto it = m.find(name);
  return it == m.end() ? "" : it->second;
}
