#include "AlogFileIndex.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "AlogNumber.h"
#include "AlogReader.h"
#include "GzipDecoder.h"
#include "NodeName.h"

namespace {

// Reads up to `n` bytes at `off` into `buf`; short only at the end of the file.
size_t preadInto(int fd, uint64_t off, char* buf, size_t n) {
  size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd, buf + got, n - got, static_cast<off_t>(off + got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got += static_cast<size_t>(r);
  }
  return got;
}

std::string preadString(int fd, uint64_t off, size_t n) {
  std::string out(n, '\0');
  out.resize(preadInto(fd, off, out.data(), n));
  return out;
}

bool writeAll(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// The time of the last entry in the last 64 kB of the file, if any.
std::optional<double> tailTime(int fd, uint64_t size) {
  const uint64_t from = size > 65536 ? size - 65536 : 0;
  const std::string tail = preadString(fd, from, static_cast<size_t>(size - from));
  size_t end = tail.size();
  while (end > 0) {
    size_t begin = tail.rfind('\n', end - 1);
    begin = begin == std::string::npos ? 0 : begin + 1;
    if (begin == 0 && from > 0) break;  // a line cut by the window: not trusted
    AlogEntry e;
    if (parseAlogLine(std::string_view(tail).substr(begin, end - begin), e) == AlogLineKind::Entry)
      return e.timestamp;
    if (begin == 0) break;
    end = begin - 1;
  }
  return std::nullopt;
}

}  // namespace

AlogFileIndex::AlogFileIndex(std::vector<std::string> tracked, KeyFunction key)
    : indexed_time_(-std::numeric_limits<double>::infinity()), key_(std::move(key)) {
  for (std::string& v : tracked) tracked_[std::move(v)];
}

AlogFileIndex::~AlogFileIndex() {
  gzip_.reset();
  if (gz_fd_ >= 0) ::close(gz_fd_);
  if (fd_ >= 0) ::close(fd_);
}

bool AlogFileIndex::open(const std::string& path, std::string& why) {
  path_ = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    why = path + ": " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  ::fstat(fd, &st);
  file_size_ = static_cast<uint64_t>(st.st_size);
  if (isGzipFile(fd)) {
    gz_fd_ = fd;
    gzip_ = std::make_unique<GzipDecoder>(gz_fd_);
    // The decompressed data goes to an unlinked file: gone when we are, whatever happens.
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/alogview_XXXXXX";
    fd_ = ::mkstemp(templ.data());
    if (fd_ < 0) {
      why = "no temporary file for the data of " + path + ": " + std::strerror(errno);
      return false;
    }
    ::unlink(templ.c_str());
  } else {
    fd_ = fd;
    tail_time_ = tailTime(fd_, file_size_);
  }
  // The header (LOGSTART) comes in the first block.
  indexSome(64 * 1024);
  if (scanned_ == 0 && complete_) {
    why = path + ": empty or unreadable";
    return false;
  }
  return true;
}

size_t AlogFileIndex::readBlock(size_t want) {
  // One buffer for every block: fresh 4 MB allocations cost more in page faults than the
  // parsing does.
  if (block_.size() < want) block_.resize(want);
  if (!gzip_) {
    const size_t got = preadInto(fd_, read_pos_, block_.data(), want);
    read_pos_ += got;
    return got;
  }
  size_t got = 0;
  while (got < want) {
    const ssize_t r = gzip_->read(block_.data() + got, want - got);
    if (r <= 0) break;  // the end, or damage: what came before is kept
    got += static_cast<size_t>(r);
  }
  if (got > 0 && !writeAll(fd_, block_.data(), got)) return 0;
  read_pos_ = static_cast<uint64_t>(::lseek(gz_fd_, 0, SEEK_CUR));
  return got;
}

bool AlogFileIndex::indexSome(size_t bytes) {
  if (complete_) return false;
  const size_t size = readBlock(std::max<size_t>(bytes, 4096));
  const std::string_view block(block_.data(), size);
  if (size == 0) {
    // A last line without '\n' still counts (the tools call it truncated).
    if (!carry_.empty()) indexLine(carry_, scanned_ - carry_.size());
    carry_.clear();
    complete_ = true;
    return false;
  }
  const uint64_t block_start = scanned_;
  scanned_ += block.size();
  size_t pos = 0;
  if (!carry_.empty()) {
    const size_t nl = block.find('\n');
    if (nl == std::string_view::npos) {
      carry_ += block;
      return true;
    }
    carry_.append(block.substr(0, nl));
    indexLine(carry_, block_start - (carry_.size() - nl));
    carry_.clear();
    pos = nl + 1;
  }
  while (pos < block.size()) {
    const char* nl =
        static_cast<const char*>(std::memchr(block.data() + pos, '\n', block.size() - pos));
    if (!nl) {
      carry_.assign(block.substr(pos));
      break;
    }
    const size_t end = static_cast<size_t>(nl - block.data());
    indexLine(block.substr(pos, end - pos), block_start + pos);
    pos = end + 1;
  }
  return true;
}

void AlogFileIndex::indexLine(std::string_view line, uint64_t off) {
  AlogEntry e;
  const AlogLineKind kind = parseAlogLine(line, e);
  if (kind == AlogLineKind::Comment) {
    if (!log_start_) log_start_ = parseLogStartLine(line);
    return;
  }
  if (kind != AlogLineKind::Entry || hasNegativeTime(e)) return;
  if (!have_first_) first_time_ = e.timestamp, have_first_ = true;
  indexed_time_ = std::max(indexed_time_, e.timestamp);
  if (node_.empty())
    if (auto n = nodeNameOfSource(e.src)) node_ = *n;

  auto it = vars_.find(e.var);
  if (it == vars_.end()) {
    it = vars_.emplace(std::string(e.var), VarInfo{}).first;
    it->second.first = e.timestamp;
    it->second.tracked = tracked_.count(e.var) > 0;
  }
  VarInfo& v = it->second;
  ++v.count;
  v.last = e.timestamp;
  if (v.last_source != e.src) {
    v.last_source = std::string(e.src);
    v.sources.insert(v.last_source);
  }
  if (v.numeric && !hasNumericValue(e)) v.numeric = false;
  if (!v.tracked) return;
  Track& track = tracked_.find(e.var)->second;
  if (key_) {
    std::string k = key_(e.var, trimmedValue(e));
    if (!k.empty())
      track.by_key[std::move(k)].push_back(static_cast<uint32_t>(track.entries.size()));
  }
  track.entries.push_back({e.timestamp, off});
}

void AlogFileIndex::indexUntil(double t) {
  while (!complete_ && indexed_time_ <= t) indexSome();
}

double AlogFileIndex::progress() const {
  if (complete_) return 1;
  if (file_size_ == 0) return 0;
  return std::min(1.0, double(read_pos_) / double(file_size_));
}

double AlogFileIndex::lastTime() const {
  if (complete_ || !tail_time_) return indexed_time_;
  return std::max(*tail_time_, indexed_time_);
}

const std::vector<AlogFileIndex::Entry>& AlogFileIndex::entries(const std::string& var) const {
  static const std::vector<Entry> none;
  auto it = tracked_.find(var);
  return it == tracked_.end() ? none : it->second.entries;
}

const AlogFileIndex::KeyMap& AlogFileIndex::keys(const std::string& var) const {
  static const KeyMap none;
  auto it = tracked_.find(var);
  return it == tracked_.end() ? none : it->second.by_key;
}

std::vector<AlogFileIndex::Entry> AlogFileIndex::scan(const std::string& var) const {
  std::vector<Entry> out;
  if (auto it = tracked_.find(var); it != tracked_.end()) return it->second.entries;
  auto info = vars_.find(var);
  if (info == vars_.end()) return out;
  out.reserve(info->second.count);
  constexpr size_t kBlock = 4u << 20;
  std::vector<char> buf(kBlock);
  size_t carry = 0;  // bytes of a cut line kept at the front of buf
  for (uint64_t pos = 0; pos < scanned_;) {
    const size_t want = static_cast<size_t>(std::min<uint64_t>(kBlock - carry, scanned_ - pos));
    const size_t got = preadInto(fd_, pos, buf.data() + carry, want);
    if (got == 0) break;
    const uint64_t start = pos - carry;
    pos += got;
    const std::string_view block(buf.data(), carry + got);
    size_t at = 0;
    for (;;) {
      const size_t nl = block.find('\n', at);
      if (nl == std::string_view::npos) break;
      const std::string_view line = block.substr(at, nl - at);
      // Cheap test first: the variable's name must appear in the line.
      if (line.find(var) != std::string_view::npos) {
        AlogEntry e;
        if (parseAlogLine(line, e) == AlogLineKind::Entry && e.var == var && !hasNegativeTime(e))
          out.push_back({e.timestamp, start + at});
      }
      at = nl + 1;
    }
    carry = block.size() - at;
    if (carry == kBlock) carry = 0;  // a line longer than the buffer: skipped
    std::memmove(buf.data(), buf.data() + at, carry);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry& a, const Entry& b) { return a.t < b.t; });
  return out;
}

std::string AlogFileIndex::lineAt(uint64_t off) const {
  std::string line;
  for (size_t chunk = 512;; chunk *= 4) {
    line = preadString(fd_, off, chunk);
    const size_t nl = line.find('\n');
    if (nl != std::string::npos) return line.substr(0, nl);
    if (line.size() < chunk) return line;  // the last line of the file
  }
}

bool AlogFileIndex::entryAt(uint64_t off, std::string& storage, AlogEntry& entry) const {
  storage = lineAt(off);
  return parseAlogLine(storage, entry) == AlogLineKind::Entry;
}

size_t countUpTo(const std::vector<AlogFileIndex::Entry>& entries, double t) {
  return static_cast<size_t>(
      std::partition_point(entries.begin(), entries.end(),
                           [t](const AlogFileIndex::Entry& e) { return e.t <= t; }) -
      entries.begin());
}
