// Buffered output to a file or stdout through write(2): one system call per megabyte
// instead of per line, and write errors (full disk) are noticed, not lost.
#pragma once

#include <string>
#include <string_view>

class OutputBuffer {
 public:
  OutputBuffer() = default;  // stdout
  ~OutputBuffer();
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  // Creates or truncates `path`; false (see error()) if it cannot.
  bool openFile(const std::string& path);

  void write(std::string_view text) {
    buffer_.append(text);
    if (buffer_.size() >= kFlushBytes) flush();
  }
  void writeLine(std::string_view text) {
    buffer_.append(text);
    buffer_.push_back('\n');
    if (buffer_.size() >= kFlushBytes) flush();
  }
  // Direct access for formatters that append in place.
  std::string& pending() { return buffer_; }
  void maybeFlush() {
    if (buffer_.size() >= kFlushBytes) flush();
  }

  // False once any write failed.
  bool flush();
  bool close();
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  static constexpr size_t kFlushBytes = 1 << 20;
  int fd_ = 1;
  bool owns_fd_ = false;
  std::string path_ = "stdout";
  std::string buffer_;
  std::string error_;
};
