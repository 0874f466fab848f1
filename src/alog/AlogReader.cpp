#include "AlogReader.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace {
// Large enough that read(2) overhead vanishes, small enough to stay in L2/L3 reach.
constexpr size_t kInitialBuffer = 1 << 20;
}  // namespace

AlogReader::~AlogReader() {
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
  buffer_.resize(kInitialBuffer);
  return true;
}

bool AlogReader::refill() {
  if (eof_ || fd_ < 0) return false;
  // Keep the unfinished line, moved to the front; grow only when one line fills it all.
  const size_t pending = end_ - begin_;
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, pending);
    begin_ = 0;
    end_ = pending;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n > 0) {
      end_ += static_cast<size_t>(n);
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      read_failed_ = true;
      error_ = std::string("read error on ") + path_ + ": " + std::strerror(errno);
    }
    eof_ = true;
    return false;
  }
}

bool AlogReader::nextLine(std::string_view& line) {
  size_t scanned = begin_;
  for (;;) {
    const void* nl = std::memchr(buffer_.data() + scanned, '\n', end_ - scanned);
    if (nl) {
      const size_t stop = static_cast<size_t>(static_cast<const char*>(nl) - buffer_.data());
      line = std::string_view(buffer_.data() + begin_, stop - begin_);
      begin_ = stop + 1;
      ++line_number_;
      return true;
    }
    scanned = end_ - begin_;  // offset after the refill moves the pending bytes to the front
    if (!refill()) {
      if (begin_ == end_) return false;
      line = std::string_view(buffer_.data() + begin_, end_ - begin_);
      begin_ = end_;
      ++line_number_;
      last_line_truncated_ = true;
      return true;
    }
    scanned += begin_;
  }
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
  auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + j, value);
  if (ec != std::errc() || ptr != line.data() + j) return std::nullopt;
  return value;
}
