// Byte counts on command lines: "1048576", "64K", "32M", "1G" (binary multiples, an
// optional trailing "B" or "iB" accepted: "32MiB", "64kB").
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace moos::db {
std::optional<size_t> parseByteSize(const std::string& text);
}  // namespace moos::db
