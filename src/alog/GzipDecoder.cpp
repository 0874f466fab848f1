#include "GzipDecoder.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace {
constexpr size_t kInputBytes = 1 << 20;
constexpr int kGzipOnly = 15 + 16;  // 32 KB window, gzip wrapper (no raw zlib streams)
}  // namespace

bool isGzipFile(int fd) {
  unsigned char magic[2] = {0, 0};
  const ssize_t n = ::pread(fd, magic, sizeof(magic), 0);
  return n == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

struct GzipDecoder::State {
  z_stream zs{};
  std::vector<unsigned char> input = std::vector<unsigned char>(kInputBytes);
  uint64_t consumed_before = 0;  // compressed bytes of earlier input buffers
  uint64_t member_start = 0;     // compressed offset where the current member began
  bool in_member = false;        // inflating a member that has not ended yet
  bool at_eof = false;           // the file has no more bytes
  bool done = false;
  uint64_t offset() const { return consumed_before + (zs.next_in - input.data()); }
};

GzipDecoder::GzipDecoder(int fd) : state_(std::make_unique<State>()), fd_(fd) {
  if (inflateInit2(&state_->zs, kGzipOnly) != Z_OK) {
    error_ = "gzip: out of memory";
    state_->done = true;
  }
}

GzipDecoder::~GzipDecoder() { inflateEnd(&state_->zs); }

ssize_t GzipDecoder::read(char* out, size_t capacity) {
  State& s = *state_;
  if (s.done) return error_.empty() ? 0 : -1;
  s.zs.next_out = reinterpret_cast<Bytef*>(out);
  s.zs.avail_out = static_cast<uInt>(capacity);
  while (s.zs.avail_out > 0) {
    if (s.zs.avail_in == 0 && !s.at_eof) {
      s.consumed_before += s.zs.next_in ? static_cast<uint64_t>(s.zs.next_in - s.input.data()) : 0;
      ssize_t n;
      do {
        n = ::read(fd_, s.input.data(), s.input.size());
      } while (n < 0 && errno == EINTR);
      if (n < 0) {
        error_ = std::string("read error: ") + std::strerror(errno);
        break;
      }
      s.zs.next_in = s.input.data();
      s.zs.avail_in = static_cast<uInt>(n);
      s.at_eof = n == 0;
    }
    if (s.zs.avail_in == 0 && s.at_eof) {
      if (s.in_member) {
        error_ = "gzip data cut short: the member starting at compressed byte " +
                 std::to_string(s.member_start) + " ends at byte " + std::to_string(s.offset()) +
                 " without its trailer";
      }
      break;
    }
    if (!s.in_member) {
      s.in_member = true;
      s.member_start = s.offset();
    }
    const int rc = inflate(&s.zs, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      // One member done; another may follow (pLogger writes one per chunk).
      s.in_member = false;
      inflateReset(&s.zs);
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      error_ = "corrupt gzip data in the member starting at compressed byte " +
               std::to_string(s.member_start) + " (near byte " + std::to_string(s.offset()) +
               "): " + (s.zs.msg ? s.zs.msg : "inflate failed");
      break;
    }
  }
  const size_t produced = capacity - s.zs.avail_out;
  if (!error_.empty() || (s.zs.avail_in == 0 && s.at_eof)) s.done = true;
  if (produced > 0) return static_cast<ssize_t>(produced);
  return error_.empty() ? 0 : -1;
}
