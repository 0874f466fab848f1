// Streams an .alog file line by line, so memory stays flat in the file size and lines come
// out as views (no per-line allocation). A gzip file (.alog.gz, by its magic bytes) is
// decompressed on the way, members one after another. A background thread reads the next blocks
// while the tool works on the current one, so reading and parsing use both cores. It also keeps the
// damage report every tool gives: the first line that is not a valid entry.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "AlogEntry.h"
#include "GzipDecoder.h"

class AlogReader {
 public:
  AlogReader() = default;
  ~AlogReader();
  AlogReader(const AlogReader&) = delete;
  AlogReader& operator=(const AlogReader&) = delete;

  // Opens `path` for reading; false (see error()) if it cannot be opened.
  bool open(const std::string& path);

  // The next line without its '\n'. A last line with no '\n' is the mark of a truncated
  // file: it is returned but counted as bad. False at the end of the input.
  bool nextLine(std::string_view& line);

  // The next line parsed; Malformed lines (and a truncated last line) are recorded as bad.
  // The LOGSTART header value is captured on the way.
  bool next(AlogEntry& entry, AlogLineKind& kind);

  // Convenience for tools that only want entries: skips comment, blank and bad lines.
  bool nextEntry(AlogEntry& entry);

  uint64_t lineNumber() const { return line_number_; }
  // 0 when every line so far was fine.
  uint64_t firstBadLine() const { return first_bad_line_; }
  uint64_t badLineCount() const { return bad_lines_; }
  // True once a read(2) failed (I/O error) or the gzip data ended early or is corrupt: the
  // rest of the file is unknown (error() says where).
  bool readFailed() const;
  // The LOGSTART value from the header, once it has been read.
  std::optional<double> logStart() const { return log_start_; }
  std::string error() const;
  const std::string& path() const { return path_; }

 private:
  struct Block {
    std::vector<char> bytes;
    size_t size = 0;
  };
  void readAhead();            // the background thread
  bool takeBlock(Block& out);  // false at the end of the input
  void giveBack(Block& block);
  void markBadLine();

  int fd_ = -1;
  std::unique_ptr<GzipDecoder> gzip_;  // set for gzip files: blocks hold decompressed bytes
  std::string path_;
  uint64_t line_number_ = 0;
  uint64_t first_bad_line_ = 0;
  uint64_t bad_lines_ = 0;
  std::optional<double> log_start_;

  // Consumer side: the block being split, and a line that spans blocks.
  Block current_;
  bool have_current_ = false;
  size_t pos_ = 0;
  std::string carry_;
  bool carry_returned_ = false;
  bool last_line_truncated_ = false;

  // Shared with the reading thread, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Block> full_;
  std::vector<Block> free_;
  size_t blocks_made_ = 0;
  bool finished_ = false;  // reading thread is done (end of file or error)
  bool stop_ = false;      // destructor asks the thread to quit
  bool read_failed_ = false;
  std::string error_;
  std::thread thread_;
};

// Reads LOGSTART from a header line such as "%% LOGSTART           17972247333.25286".
std::optional<double> parseLogStartLine(std::string_view line);
