#include "LogSession.h"

#include <fstream>
#include <iterator>

#include "AlogFormat.h"
#include "LogFolder.h"
#include "LogFolderName.h"
#include "YlogFormat.h"

LogSession::~LogSession() { close(); }

std::string LogSession::filePath(const std::string& extension) const {
  return folder_ + "/" + root_ + "." + extension;
}

std::string LogSession::extension(const std::string& log) const {
  return options_.compress ? log + ".gz" : log;
}

std::string LogSession::banner(const std::string& path) const {
  AlogHeaderInfo info;
  info.file_path = path;
  info.log_start = options_.record.log_start;
  info.data_type_marking = options_.record.mark_data_type;
  std::string out;
  appendAlogHeader(out, info);
  return out;
}

bool LogSession::openOutput(Output& out, const std::string& extension, std::string& error,
                            bool gzip) {
  out.id = writer_->open(filePath(extension), error, gzip);
  out.gzip = gzip;
  out.handed_off = std::chrono::steady_clock::now();
  return out.id.has_value();
}

bool LogSession::open(const LogSessionOptions& options, std::time_t wall_clock,
                      std::string& error) {
  close();
  options_ = options;
  notes_.clear();
  lines_ = 0;
  blog_size_ = 0;
  last_sync_row_ = options.record.log_start;
  root_ = logRootName(options.stem, options.time_stamp, wall_clock, options.utc);
  bool fell_back = false;
  std::string folder_error;
  auto folder = createLogFolder(options.parent, root_, folder_error, fell_back);
  if (!folder) {
    error = folder_error;
    return false;
  }
  folder_ = *folder;
  if (fell_back) notes_.push_back("could not create " + folder_error + "; logging to " + folder_);
  formatter_ = std::make_unique<LogRecordFormatter>(options.record);
  writer_ = std::make_unique<BackgroundWriter>(options.writer);
  blog_name_ = root_ + ".blog";

  bool ok = openOutput(ylog_, "ylog", error) && openOutput(blog_, "blog", error);
  const bool gz = options.compress;
  if (ok && options.async_log) ok = openOutput(alog_, extension("alog"), error, gz);
  if (ok && options.exclusion_log) ok = openOutput(xlog_, extension("xlog"), error, gz);
  if (ok && options.sync_log) ok = openOutput(slog_, "slog", error);
  if (!ok) {
    writer_.reset();
    return false;
  }
  for (auto [out, ext] : {std::pair{&alog_, extension("alog")},
                          {&xlog_, extension("xlog")},
                          {&ylog_, std::string("ylog")}})
    if (out->id) out->buffer = banner(filePath(ext));
  if (slog_.id) {
    sync_table_ = std::make_unique<SyncLogTable>(options.sync_vars);
    sync_table_->appendHeader(slog_.buffer, banner(filePath("slog")), 0.0);
  }
  // The headers go through to the kernel now, so a full disk shows at start-up.
  handOffAll();
  if (!writer_->waitWritten(5.0) || !writer_->problem().empty()) {
    error = writer_->problem().empty() ? "timed out writing the log headers" : writer_->problem();
    writer_.reset();
    return false;
  }
  copyMissionFile();
  return true;
}

void LogSession::copyMissionFile() {
  if (!options_.mission_file.empty()) {
    std::ifstream in(options_.mission_file, std::ios::binary);
    const std::string dest = filePath("_moos");
    if (!in) {
      notes_.push_back("could not read the mission file " + options_.mission_file);
    } else {
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!text.empty() && text.back() != '\n') text.push_back('\n');
      std::ofstream out(dest, std::ios::binary | std::ios::trunc);
      // The original writes each line with its own end of line and then one more.
      out << banner(dest) << text << '\n';
      out.flush();
      if (!out) notes_.push_back("could not write " + dest);
    }
  }
  if (!options_.hoof_file.empty()) {
    const std::string dest = filePath("_hoof");
    std::ifstream in(options_.hoof_file, std::ios::binary);
    std::ofstream out(dest, std::ios::binary | std::ios::trunc);
    out << in.rdbuf();
    if (!in || !out) notes_.push_back("could not copy " + options_.hoof_file + " to " + dest);
  }
}

void LogSession::setCommunity(const std::string& community) {
  options_.record.community = community;
  if (formatter_) formatter_->setCommunity(community);
}

void LogSession::logAsync(const CMOOSMsg& msg) {
  if (!writer_ || !alog_.id) return;
  ++lines_;
  if (msg.IsBinary()) {
    formatter_->appendBinaryEntry(alog_.buffer, blog_.buffer, blog_size_, blog_name_, msg);
    maybeHandOff(blog_);
  } else {
    formatter_->appendEntry(alog_.buffer, msg);
  }
  maybeHandOff(alog_);
}

void LogSession::logExcluded(const CMOOSMsg& msg) {
  if (!writer_ || !xlog_.id) return;
  ++lines_;
  if (msg.IsBinary()) {
    formatter_->appendBinaryEntry(xlog_.buffer, blog_.buffer, blog_size_, blog_name_, msg);
    maybeHandOff(blog_);
  } else {
    formatter_->appendEntry(xlog_.buffer, msg);
  }
  maybeHandOff(xlog_);
}

void LogSession::logSystem(const CMOOSMsg& msg) {
  if (!writer_ || !ylog_.id) return;
  appendYlogEntry(ylog_.buffer, msg.GetTime() - options_.record.log_start, msg);
  maybeHandOff(ylog_);
}

void LogSession::noteSync(const CMOOSMsg& msg) {
  if (sync_table_) sync_table_->note(msg);
}

void LogSession::writeSyncRowIfDue(double now, double period) {
  if (!sync_table_ || !writer_ || now - last_sync_row_ < period) return;
  last_sync_row_ = now;
  sync_table_->appendRow(slog_.buffer, now - options_.record.log_start);
  maybeHandOff(slog_);
}

std::optional<std::string> LogSession::copyFile(const std::string& source, std::string& error) {
  if (!writer_) {
    error = "no log folder is open";
    return std::nullopt;
  }
  return copyIntoLogFolder(source, folder_, error);
}

void LogSession::handOff(Output& out) {
  if (out.id && writer_) writer_->write(*out.id, out.buffer);
  out.buffer.clear();
  out.handed_off = std::chrono::steady_clock::now();
}

void LogSession::handOffAll() {
  for (Output* out : {&alog_, &xlog_, &ylog_, &blog_, &slog_}) handOff(*out);
}

void LogSession::flush() {
  const auto now = std::chrono::steady_clock::now();
  const std::chrono::duration<double> interval(options_.gzip_member_interval_s);
  for (Output* out : {&alog_, &xlog_, &ylog_, &blog_, &slog_})
    if (!out->gzip || now - out->handed_off >= interval) handOff(*out);
}

bool LogSession::waitWritten(double timeout_s) {
  return !writer_ || writer_->waitWritten(timeout_s);
}

bool LogSession::close(double timeout_s) {
  if (!writer_) return true;
  handOffAll();
  writer_->waitWritten(timeout_s);
  writer_->close();
  const bool lossless = writer_->bytesDropped() == 0;
  last_problem_ = writer_->problem();
  last_dropped_ = writer_->bytesDropped();
  writer_.reset();
  sync_table_.reset();
  for (Output* out : {&alog_, &xlog_, &ylog_, &blog_, &slog_}) *out = Output{};
  return lossless;
}

std::string LogSession::problem() const { return writer_ ? writer_->problem() : last_problem_; }

uint64_t LogSession::bytesDropped() const {
  return writer_ ? writer_->bytesDropped() : last_dropped_;
}
