#include "OutputBuffer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

OutputBuffer::~OutputBuffer() { close(); }

bool OutputBuffer::openFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    error_ = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  fd_ = fd;
  owns_fd_ = true;
  path_ = path;
  return true;
}

bool OutputBuffer::flush() {
  size_t done = 0;
  while (done < buffer_.size() && error_.empty()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = "write error on " + path_ + ": " + std::strerror(errno);
      break;
    }
    done += static_cast<size_t>(n);
  }
  buffer_.clear();
  return error_.empty();
}

bool OutputBuffer::close() {
  flush();
  if (owns_fd_) {
    if (::close(fd_) != 0 && error_.empty()) {
      error_ = "cannot close " + path_ + ": " + std::strerror(errno);
    }
    owns_fd_ = false;
    fd_ = 1;
  }
  return error_.empty();
}
