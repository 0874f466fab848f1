#include "ViewerIds.h"

#include <string_view>

namespace {
constexpr std::string_view kIds = "abcdfgijklmoqstvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
}

std::optional<char> viewerId(size_t index) {
  if (index >= kIds.size()) return std::nullopt;
  return kIds[index];
}

std::optional<size_t> viewerIndex(char id) {
  const size_t at = kIds.find(id);
  if (at == std::string_view::npos) return std::nullopt;
  return at;
}
