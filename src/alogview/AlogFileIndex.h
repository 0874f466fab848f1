// One .alog (or .alog.gz) opened for replay without loading it: the file is read once, in
// steps, front to back, and what a replay needs is kept as an index: every variable's line
// count, time span, sources and whether it is numeric, and for the variables asked for
// ("tracked": the scene's, the helm's) the time and byte offset of each line, in time order.
// Lines are read back by offset when they are wanted (pread), so memory grows with the
// tracked lines, not with the file. A gzip file is decompressed as it is indexed into an
// unlinked temporary file, which the offsets then refer to.
//
// Indexing is incremental (indexSome, indexUntil) so a viewer shows its first frame as soon
// as the start of the log is indexed and goes on indexing behind it. Not thread-safe: the
// caller serialises indexing and reading (ReplayLogs holds the lock).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "AlogEntry.h"

class GzipDecoder;

class AlogFileIndex {
 public:
  struct Entry {
    double t;      // the time column (seconds since LOGSTART)
    uint64_t off;  // byte offset of the line
  };
  // What a tracked line is about, for lookups by key ("" for none): the vehicle of a node
  // report, the label of a shape (SceneReplay's sceneKeyOf).
  using KeyFunction = std::function<std::string(std::string_view var, std::string_view value)>;
  // Per key, the positions in entries(var) of its lines.
  using KeyMap = std::unordered_map<std::string, std::vector<uint32_t>>;
  struct VarInfo {
    uint64_t count = 0;
    double first = 0, last = 0;
    bool numeric = true;  // every value so far read as a number
    bool tracked = false;
    std::set<std::string> sources;
    std::string last_source;  // saves a set lookup for the usual run of one source
  };

  explicit AlogFileIndex(std::vector<std::string> tracked, KeyFunction key = nullptr);
  ~AlogFileIndex();
  AlogFileIndex(const AlogFileIndex&) = delete;
  AlogFileIndex& operator=(const AlogFileIndex&) = delete;

  // Opens the file and reads its header (LOGSTART) and, for a plain file, its last line's
  // time. False with `why` if it cannot be read.
  bool open(const std::string& path, std::string& why);
  const std::string& path() const { return path_; }

  // Indexes about `bytes` more of the file; false once the whole file is indexed.
  bool indexSome(size_t bytes = 4u << 20);
  // Indexes until a line later than `t` was read, or to the end.
  void indexUntil(double t);
  bool complete() const { return complete_; }
  double progress() const;  // fraction of the file indexed, 0..1
  // The latest time indexed so far (-inf before the first entry).
  double indexedTime() const { return indexed_time_; }

  std::optional<double> logStart() const { return log_start_; }
  // The node the log belongs to (from the MOOSDB_<node> source), "" until seen.
  const std::string& node() const { return node_; }
  double firstTime() const { return first_time_; }
  // The last line's time: from the file's tail at open for a plain file, else as indexed.
  double lastTime() const;

  using VarMap = std::map<std::string, VarInfo, std::less<>>;
  const VarMap& variables() const { return vars_; }
  // The tracked entries of `var` indexed so far, in file order (which is time order but for
  // the few lines a log has late; empty for variables not tracked).
  const std::vector<Entry>& entries(const std::string& var) const;
  const KeyMap& keys(const std::string& var) const;
  // Every line of `var` in the indexed part, read from the file (for variables not tracked).
  std::vector<Entry> scan(const std::string& var) const;

  // The line at `off` (without its '\n'); "" past the end.
  std::string lineAt(uint64_t off) const;
  // The line at `off` parsed; `storage` keeps the text the entry's views point into.
  bool entryAt(uint64_t off, std::string& storage, AlogEntry& entry) const;
  uint64_t bytesIndexed() const { return scanned_; }

 private:
  size_t readBlock(size_t want);  // into block_; the bytes read
  void indexLine(std::string_view line, uint64_t off);

  std::string path_;
  int fd_ = -1;     // the file, or the temporary copy of a gzip file's data
  int gz_fd_ = -1;  // the gzip file itself
  std::unique_ptr<GzipDecoder> gzip_;
  uint64_t file_size_ = 0;  // of the file as given (compressed size for gzip)
  uint64_t scanned_ = 0;    // bytes of (decompressed) data indexed
  uint64_t read_pos_ = 0;   // bytes of the file as given read so far
  std::string carry_;       // a line cut by the end of a block
  std::vector<char> block_;
  bool complete_ = false;

  std::optional<double> log_start_;
  std::string node_;
  double first_time_ = 0;
  bool have_first_ = false;
  double indexed_time_;
  std::optional<double> tail_time_;

  struct Track {
    std::vector<Entry> entries;
    KeyMap by_key;
  };
  KeyFunction key_;
  std::map<std::string, Track, std::less<>> tracked_;
  VarMap vars_;
};

// How many of `entries` (in file order, so nearly in time order) are at or before `t`.
size_t countUpTo(const std::vector<AlogFileIndex::Entry>& entries, double t);
