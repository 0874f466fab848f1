// A big log for the benchmarks (bench_alog, bench_alogview): copies of a real one written end
// to end, each shifted to start where the previous ended, so it has a real mission's mix of
// lines and one long, ordered time line.
#pragma once

#include <cstdint>
#include <filesystem>

// Writes copies of `source` until the file reaches `target_bytes`; returns the time span
// covered. Exits with a message if a file cannot be read or written.
double writeTiledAlog(const std::filesystem::path& source, const std::filesystem::path& out_path,
                      uintmax_t target_bytes);
