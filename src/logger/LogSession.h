// One logging session (essentials.md §4.4-§4.8): the stamped folder, the .alog/.xlog/.ylog/
// .blog/.slog files with their headers, the copy of the mission file, and the lines that go
// into them. This is pLogger without the MOOS side, so it is tested without a MOOSDB.
//
// Lines are formatted into per-file buffers on the caller's thread and handed to a
// BackgroundWriter at every flush() (pLogger calls it each Iterate) and whenever a buffer
// passes `handoff_bytes`; close() writes everything out before it returns.
//
// With `compress` (CompressAlogs) the .alog and .xlog are ROOT.alog.gz/ROOT.xlog.gz, and
// their buffers go to the writer at most every `gzip_member_interval_s` real seconds (or at
// `handoff_bytes`), each hand-over becoming one gzip member: bigger members compress better,
// and a killed logger still leaves a valid file missing at most that interval.
#pragma once

#include <chrono>
#include <cstdint>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BackgroundWriter.h"
#include "LogRecordFormatter.h"
#include "MOOSMsg.h"
#include "SyncLogTable.h"

struct LogSessionOptions {
  std::string stem = "MOOSLog";        // `File`
  std::string parent = "./";           // `PATH` or the global GlobalLogPath
  bool time_stamp = true;              // `FileTimeStamp`
  bool utc = false;                    // `UTCLogDirectories`
  bool async_log = true;               // write the .alog
  bool exclusion_log = false;          // write the .xlog
  bool sync_log = false;               // write the .slog
  std::vector<std::string> sync_vars;  // .slog columns, in Log order
  std::string mission_file;            // copied as ROOT._moos when set and readable
  std::string hoof_file;               // copied as ROOT._hoof when set (legacy pHelm TaskFile)
  LogRecordOptions record;             // record.log_start is LOGSTART
  size_t handoff_bytes = 256u << 10;
  bool compress = false;  // `CompressAlogs`: gzip the .alog and .xlog
  double gzip_member_interval_s = 1.0;
  BackgroundWriter::Options writer;
};

class LogSession {
 public:
  LogSession() = default;
  ~LogSession();
  LogSession(const LogSession&) = delete;
  LogSession& operator=(const LogSession&) = delete;

  // Creates the folder (named from `wall_clock`) and the files, and writes their headers
  // through to the kernel, so an unwritable place fails here. False, with `error`, if the
  // session cannot log at all; notes() then lists lesser problems (folder fell back to ./,
  // mission file not copied).
  bool open(const LogSessionOptions& options, std::time_t wall_clock, std::string& error);
  bool isOpen() const { return writer_ != nullptr; }
  const std::string& folder() const { return folder_; }
  const std::string& root() const { return root_; }
  std::string filePath(const std::string& extension) const;  // "<folder>/<root>.<ext>"
  // "alog" or, with compression, "alog.gz"; the same for "xlog".
  std::string extension(const std::string& log) const;
  const std::vector<std::string>& notes() const { return notes_; }
  // This community, against which MarkExternalCommunityMessages compares.
  void setCommunity(const std::string& community);

  void logAsync(const CMOOSMsg& msg);     // .alog (binary payloads into the .blog)
  void logExcluded(const CMOOSMsg& msg);  // .xlog
  void logSystem(const CMOOSMsg& msg);    // .ylog (MOOS_DEBUG / MOOS_SYSTEM)
  // .slog: remembers the value and writes a row when `now` is a sync period past the last.
  void noteSync(const CMOOSMsg& msg);
  void writeSyncRowIfDue(double now, double period);

  // Copies a file into the folder (`<stem>._<ext>`); the destination, or nothing with `error`.
  std::optional<std::string> copyFile(const std::string& source, std::string& error);

  // Hands every buffered line to the writer thread (compressed logs: if their interval is up).
  void flush();
  // Waits up to `timeout_s` for what flush() handed over to reach the kernel.
  bool waitWritten(double timeout_s);
  // Flushes, waits up to `timeout_s` for the disk, closes the files. False if lines were
  // lost (see problem()).
  bool close(double timeout_s = 10.0);

  // The writer's current problem, "" when writing works.
  std::string problem() const;
  uint64_t bytesDropped() const;
  uint64_t linesLogged() const { return lines_; }

 private:
  struct Output {
    std::optional<BackgroundWriter::FileId> id;
    std::string buffer;
    bool gzip = false;
    std::chrono::steady_clock::time_point handed_off{};
  };
  bool openOutput(Output& out, const std::string& extension, std::string& error, bool gzip = false);
  std::string banner(const std::string& path) const;
  void handOff(Output& out);
  void maybeHandOff(Output& out) {
    if (out.buffer.size() >= options_.handoff_bytes) handOff(out);
  }
  void copyMissionFile();
  void handOffAll();

  LogSessionOptions options_;
  std::unique_ptr<LogRecordFormatter> formatter_;
  std::unique_ptr<BackgroundWriter> writer_;
  std::unique_ptr<SyncLogTable> sync_table_;
  std::string folder_;
  std::string root_;
  std::string blog_name_;
  std::vector<std::string> notes_;
  Output alog_, xlog_, ylog_, blog_, slog_;
  uint64_t blog_size_ = 0;
  uint64_t lines_ = 0;
  double last_sync_row_ = 0;
  std::string last_problem_;  // the writer's, kept after close()
  uint64_t last_dropped_ = 0;
};
