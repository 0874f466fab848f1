// Streaming gunzip of an open file, for the tools that read .alog.gz: what pLogger's
// CompressAlogs writes (a series of whole gzip members, RFC 1952 §2.2), what `gzip` writes,
// and the original's compressed fixture logs. Members follow one another until the end of the
// file. Memory stays at one input buffer whatever the file size. A file that ends inside a
// member (pLogger killed mid-write, a copy cut short) gives everything up to the cut and then
// an error naming the compressed byte offset where the data stopped.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

// True if the file at `fd` starts with the gzip magic (1f 8b); the offset is left at 0.
bool isGzipFile(int fd);

class GzipDecoder {
 public:
  explicit GzipDecoder(int fd);  // reads `fd` from its current offset; does not close it
  ~GzipDecoder();
  GzipDecoder(const GzipDecoder&) = delete;
  GzipDecoder& operator=(const GzipDecoder&) = delete;

  // Up to `capacity` decompressed bytes into `out`; 0 at the end of the data, -1 on damage
  // or a read error (see error()). Bytes decoded before the damage are all returned first.
  ssize_t read(char* out, size_t capacity);
  const std::string& error() const { return error_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  int fd_;
  std::string error_;
};
