#include "AlogReader.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "AlogNumber.h"
#include "GzipDecoder.h"

namespace {
// Blocks large enough that read(2) overhead vanishes; three of them bound the memory.
constexpr size_t kBlockBytes = 4 << 20;
constexpr size_t kMaxBlocks = 3;
}  // namespace

AlogReader::~AlogReader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) ::close(fd_);
}

bool AlogReader::open(const std::string& path) {
  path_ = path;
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    error_ = std::string("cannot open ") + path + ": " + std::strerror(errno);
    return false;
  }
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
  if (isGzipFile(fd_)) gzip_ = std::make_unique<GzipDecoder>(fd_);
  thread_ = std::thread([this] { readAhead(); });
  return true;
}

bool AlogReader::readFailed() const {
  std::lock_guard lock(mutex_);
  return read_failed_;
}

std::string AlogReader::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void AlogReader::readAhead() {
  for (;;) {
    Block block;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || !free_.empty() || blocks_made_ < kMaxBlocks; });
      if (stop_) return;
      if (!free_.empty()) {
        block = std::move(free_.back());
        free_.pop_back();
      } else {
        ++blocks_made_;
      }
    }
    block.bytes.resize(kBlockBytes);
    block.size = 0;
    bool end = false;
    std::string failure;
    while (block.size < block.bytes.size()) {
      char* at = block.bytes.data() + block.size;
      const size_t room = block.bytes.size() - block.size;
      const ssize_t n = gzip_ ? gzip_->read(at, room) : ::read(fd_, at, room);
      if (n < 0 && !gzip_ && errno == EINTR) continue;
      if (n < 0 && gzip_) failure = path_ + ": " + gzip_->error();
      if (n < 0 && !gzip_)
        failure = std::string("read error on ") + path_ + ": " + std::strerror(errno);
      if (n <= 0) {
        end = true;
        break;
      }
      block.size += static_cast<size_t>(n);
    }
    {
      std::lock_guard lock(mutex_);
      if (block.size > 0) full_.push_back(std::move(block));
      if (!failure.empty()) {
        read_failed_ = true;
        error_ = failure;
      }
      if (end) finished_ = true;
    }
    changed_.notify_all();
    if (end) return;
  }
}

bool AlogReader::takeBlock(Block& out) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !full_.empty() || finished_; });
  if (full_.empty()) return false;
  out = std::move(full_.front());
  full_.pop_front();
  return true;
}

void AlogReader::giveBack(Block& block) {
  {
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(block));
  }
  changed_.notify_all();
}

bool AlogReader::nextLine(std::string_view& line) {
  if (carry_returned_) {
    carry_.clear();
    carry_returned_ = false;
  }
  if (fd_ < 0) return false;
  for (;;) {
    if (have_current_) {
      const char* begin = current_.bytes.data() + pos_;
      const size_t left = current_.size - pos_;
      const void* nl = std::memchr(begin, '\n', left);
      if (nl) {
        const size_t length = static_cast<size_t>(static_cast<const char*>(nl) - begin);
        pos_ += length + 1;
        ++line_number_;
        if (carry_.empty()) {
          line = std::string_view(begin, length);
        } else {
          carry_.append(begin, length);
          line = carry_;
          carry_returned_ = true;
        }
        return true;
      }
      // The rest of this block starts a line that ends in a later one.
      carry_.append(begin, left);
      have_current_ = false;
      giveBack(current_);
    }
    if (!takeBlock(current_)) break;
    have_current_ = true;
    pos_ = 0;
  }
  if (carry_.empty()) return false;
  ++line_number_;
  line = carry_;
  carry_returned_ = true;
  last_line_truncated_ = true;
  return true;
}

void AlogReader::markBadLine() {
  ++bad_lines_;
  if (first_bad_line_ == 0) first_bad_line_ = line_number_;
}

bool AlogReader::next(AlogEntry& entry, AlogLineKind& kind) {
  std::string_view line;
  if (!nextLine(line)) return false;
  kind = parseAlogLine(line, entry);
  if (last_line_truncated_ && kind != AlogLineKind::Blank) kind = AlogLineKind::Malformed;
  if (kind == AlogLineKind::Malformed) {
    markBadLine();
  } else if (kind == AlogLineKind::Comment && !log_start_) {
    log_start_ = parseLogStartLine(line);
  }
  return true;
}

bool AlogReader::nextEntry(AlogEntry& entry) {
  AlogLineKind kind;
  while (next(entry, kind)) {
    if (kind == AlogLineKind::Entry) return true;
  }
  return false;
}

std::optional<double> parseLogStartLine(std::string_view line) {
  const size_t at = line.find("LOGSTART");
  if (at == std::string_view::npos) return std::nullopt;
  size_t i = at + 8;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  size_t j = i;
  while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
  double value = 0;
  if (!parseAlogNumber(line.substr(i, j - i), value)) return std::nullopt;
  return value;
}
