// Keeps at most N output files open while lines go to many of them: a file closed to
// make room is reopened for appending when its next line comes. Each file starts with the
// header lines given at construction (none for alogsplit's .klog files).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

class KlogFileCache {
 public:
  KlogFileCache(std::string dir, size_t max_open, std::vector<std::string> header)
      : dir_(std::move(dir)), max_open_(max_open < 1 ? 1 : max_open), header_(std::move(header)) {}
  ~KlogFileCache();
  KlogFileCache(const KlogFileCache&) = delete;
  KlogFileCache& operator=(const KlogFileCache&) = delete;

  // Appends `line` and '\n' to dir/name; false (see error()) on failure.
  bool append(const std::string& name, std::string_view line);
  bool closeAll();
  size_t created() const { return files_.size(); }
  const std::string& error() const { return error_; }

 private:
  struct Slot {
    std::FILE* file = nullptr;
    uint64_t last_use = 0;
  };
  bool closeLeastRecent();

  std::string dir_;
  size_t max_open_;
  std::vector<std::string> header_;
  std::unordered_map<std::string, Slot> files_;
  size_t open_ = 0;
  uint64_t clock_ = 0;
  std::string error_;
};
