#include "NodeName.h"

#include "AlogReader.h"

std::optional<std::string> nodeNameOfSource(std::string_view src) {
  constexpr std::string_view kPrefix = "MOOSDB_";
  if (!src.starts_with(kPrefix) || src.size() == kPrefix.size()) return std::nullopt;
  return std::string(src.substr(kPrefix.size()));
}

std::optional<std::string> findNodeName(AlogReader& reader) {
  AlogEntry entry;
  while (reader.nextEntry(entry)) {
    if (auto name = nodeNameOfSource(entry.src)) return name;
  }
  return std::nullopt;
}
