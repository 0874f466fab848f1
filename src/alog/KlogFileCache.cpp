#include "KlogFileCache.h"

#include <cerrno>
#include <cstring>

KlogFileCache::~KlogFileCache() { closeAll(); }

bool KlogFileCache::closeLeastRecent() {
  Slot* oldest = nullptr;
  for (auto& [name, slot] : files_) {
    if (slot.file && (!oldest || slot.last_use < oldest->last_use)) oldest = &slot;
  }
  if (!oldest) return true;
  const bool ok = std::fclose(oldest->file) == 0;
  oldest->file = nullptr;
  --open_;
  if (!ok) error_ = "cannot close a file in " + dir_ + ": " + std::strerror(errno);
  return ok;
}

bool KlogFileCache::append(const std::string& name, std::string_view line) {
  auto [it, fresh] = files_.try_emplace(name);
  Slot& slot = it->second;
  if (!slot.file) {
    if (open_ >= max_open_ && !closeLeastRecent()) return false;
    const std::string path = dir_ + "/" + name;
    slot.file = std::fopen(path.c_str(), fresh ? "w" : "a");
    if (!slot.file) {
      error_ = "cannot write " + path + ": " + std::strerror(errno);
      return false;
    }
    ++open_;
    if (fresh) {
      for (const auto& h : header_) {
        std::fwrite(h.data(), 1, h.size(), slot.file);
        std::fputc('\n', slot.file);
      }
    }
  }
  slot.last_use = ++clock_;
  std::fwrite(line.data(), 1, line.size(), slot.file);
  if (std::fputc('\n', slot.file) == EOF) {
    error_ = "write error in " + dir_ + "/" + name + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool KlogFileCache::closeAll() {
  bool ok = true;
  for (auto& [name, slot] : files_) {
    if (slot.file && std::fclose(slot.file) != 0) {
      ok = false;
      error_ = "cannot close " + dir_ + "/" + name + ": " + std::strerror(errno);
    }
    slot.file = nullptr;
  }
  open_ = 0;
  return ok;
}
