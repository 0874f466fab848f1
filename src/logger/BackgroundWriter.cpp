#include "BackgroundWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "GzipMember.h"

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

BackgroundWriter::BackgroundWriter(Options options) : options_(options) {
  thread_ = std::thread([this] { run(); });
}

BackgroundWriter::~BackgroundWriter() { close(); }

std::optional<BackgroundWriter::FileId> BackgroundWriter::open(const std::string& path,
                                                               std::string& error, bool gzip) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = path + ": " + std::strerror(errno);
    return std::nullopt;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  fds_.push_back(fd);
  paths_.push_back(path);
  gzip_.push_back(gzip);
  return fds_.size() - 1;
}

void BackgroundWriter::write(FileId file, std::string& bytes) {
  if (bytes.empty()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Only a failing file's chunks are refused for space: the others drain within a retry.
    const bool refuse =
        closed_ || file >= fds_.size() ||
        (failing_.count(fds_[file]) && pending_ + bytes.size() > options_.max_pending_bytes);
    if (refuse) {
      dropped_bytes_ += bytes.size();
    } else {
      pending_ += bytes.size();
      queue_.push_back(Chunk{fds_[file], std::move(bytes), 0, gzip_[file]});
    }
  }
  bytes.clear();
  wake_.notify_one();
}

bool BackgroundWriter::writeChunk(Chunk& chunk, std::string& error) {
  while (chunk.done < chunk.bytes.size()) {
    const ssize_t n =
        ::write(chunk.fd, chunk.bytes.data() + chunk.done, chunk.bytes.size() - chunk.done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::strerror(errno);
      return false;
    }
    chunk.done += static_cast<size_t>(n);
  }
  return true;
}

void BackgroundWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  Clock::time_point retry_at = Clock::now();
  while (true) {
    if (queue_.empty())
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    else  // only after a failure: wait out the retry interval
      wake_.wait_until(lock, retry_at, [&] { return stopping_ || Clock::now() >= retry_at; });
    if (queue_.empty()) {
      if (stopping_) break;
      continue;
    }
    if (!stopping_ && Clock::now() < retry_at) continue;
    std::deque<Chunk> batch;
    batch.swap(queue_);
    writing_ = true;
    lock.unlock();

    // A file that fails keeps its remaining chunks, in order, for the retry; the other
    // files' chunks are still written, so one bad file does not hold up the rest.
    std::deque<Chunk> kept;
    std::vector<std::pair<int, std::string>> failures;  // fd, error
    size_t batch_written = 0;
    size_t compressed_away = 0;  // plain bytes counted in pending_ that became no disk bytes
    size_t unencodable = 0;
    size_t grown = 0;  // disk bytes beyond the plain ones (a member of a tiny chunk)
    for (Chunk& c : batch) {
      const bool failed_before = std::any_of(failures.begin(), failures.end(),
                                             [&](const auto& f) { return f.first == c.fd; });
      if (!failed_before && c.compress) {
        c.compress = false;
        const size_t plain = c.bytes.size();
        try {
          c.bytes = gzipMember(c.bytes);
          compressed_away += plain - std::min(plain, c.bytes.size());
          grown += c.bytes.size() - std::min(plain, c.bytes.size());
        } catch (const std::runtime_error& e) {
          // A half member would spoil the file for readers: the chunk is lost instead.
          unencodable += plain;
          c.bytes.clear();
          failures.emplace_back(c.fd, e.what());
          continue;
        }
      }
      if (!failed_before) {
        const size_t before = c.done;
        std::string error;
        const bool ok = writeChunk(c, error);
        batch_written += c.done - before;
        if (ok) continue;
        failures.emplace_back(c.fd, error);
      }
      kept.push_back(std::move(c));
    }

    lock.lock();
    writing_ = false;
    written_bytes_ += batch_written;
    pending_ += grown;
    pending_ -= batch_written + compressed_away + unencodable;
    dropped_bytes_ += unencodable;
    failing_.clear();
    for (const auto& f : failures) failing_.insert(f.first);
    if (failures.empty()) {
      problem_.clear();
    } else {
      for (size_t i = 0; i < fds_.size(); ++i)
        if (fds_[i] == failures.front().first)
          problem_ = paths_[i] + ": " + failures.front().second;
      if (stopping_) {
        // Last attempt failed: those bytes cannot be written, so they count as lost. What
        // was queued meanwhile still gets its own attempt on the next turn.
        for (const Chunk& c : kept) {
          dropped_bytes_ += c.bytes.size() - c.done;
          pending_ -= c.bytes.size() - c.done;
        }
      } else {
        // Before what arrived meanwhile, to keep each file's order.
        while (!kept.empty()) {
          queue_.push_front(std::move(kept.back()));
          kept.pop_back();
        }
        retry_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options_.retry_interval_s));
      }
    }
    if (queue_.empty() || !failures.empty()) written_.notify_all();
  }
  written_.notify_all();
}

bool BackgroundWriter::waitWritten(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  written_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                    [this] { return (queue_.empty() && !writing_) || !problem_.empty(); });
  return queue_.empty() && !writing_;
}

void BackgroundWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (int fd : fds_) ::close(fd);
  fds_.clear();
}

std::string BackgroundWriter::problem() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return problem_;
}

uint64_t BackgroundWriter::bytesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_bytes_;
}

uint64_t BackgroundWriter::bytesDropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_bytes_;
}

uint64_t BackgroundWriter::bytesPending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_;
}
