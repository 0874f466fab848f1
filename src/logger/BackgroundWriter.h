// Writes log files on a thread of its own, so a slow or stalled disk never holds up the
// thread that drains the DB's mail. Callers hand over whole lines in chunks; the thread
// writes each chunk with write(2) as soon as it gets it. A failing write (full disk, I/O
// error) never throws: that file's unwritten bytes are kept and retried every
// `retry_interval_s` (the other files keep being written, once per retry meanwhile),
// problem() says what went wrong, and while more than `max_pending_bytes` wait, new chunks
// for a failing file are dropped whole and counted, so memory stays bounded and files keep
// whole lines. A file opened with `gzip` gets each chunk as one gzip member (GzipMember.h),
// compressed on the writer thread; byte counts are then those on disk.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

class BackgroundWriter {
 public:
  struct Options {
    size_t max_pending_bytes = 256u << 20;
    double retry_interval_s = 1.0;
  };
  using FileId = size_t;

  BackgroundWriter() : BackgroundWriter(Options{}) {}
  explicit BackgroundWriter(Options options);
  ~BackgroundWriter();  // close()
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  // Creates or truncates `path`. Nothing, with `error`, if it cannot.
  std::optional<FileId> open(const std::string& path, std::string& error, bool gzip = false);
  // Queues `bytes` (taken over; the string is left empty) for writing to `file`.
  void write(FileId file, std::string& bytes);
  // Waits until everything handed over has been written, or a write has failed (no use
  // waiting for a full disk), up to `timeout_s` real seconds. True if nothing is left waiting.
  bool waitWritten(double timeout_s);
  // Writes what is queued (one last attempt for bytes that keep failing), closes the files
  // and stops the thread. Later writes are dropped.
  void close();

  // The last write error ("path: strerror"), empty once writes succeed again.
  std::string problem() const;
  uint64_t bytesWritten() const;
  uint64_t bytesDropped() const;
  uint64_t bytesPending() const;

 private:
  struct Chunk {
    int fd = -1;
    std::string bytes;
    size_t done = 0;        // bytes of this chunk already written
    bool compress = false;  // still plain text, to become one gzip member before writing
  };
  void run();
  // Writes the chunk's remainder; false with `error` on a failure other than EINTR.
  static bool writeChunk(Chunk& chunk, std::string& error);

  Options options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;     // work for the thread
  std::condition_variable written_;  // the queue went empty
  std::deque<Chunk> queue_;
  std::vector<int> fds_;
  std::vector<std::string> paths_;
  std::vector<bool> gzip_;
  std::set<int> failing_;  // fds whose last write failed
  size_t pending_ = 0;     // bytes in queue_ plus the batch being written
  bool writing_ = false;
  bool stopping_ = false;
  bool closed_ = false;
  std::string problem_;
  uint64_t written_bytes_ = 0;
  uint64_t dropped_bytes_ = 0;
  std::thread thread_;
};
