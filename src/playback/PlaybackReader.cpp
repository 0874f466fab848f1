#include "PlaybackReader.h"

#include <algorithm>
#include <filesystem>

#include "MBUtils.h"
#include "WildcardMatch.h"

namespace {

bool anyMatch(const std::vector<std::string>& patterns, const std::string& text) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return wildcardMatch(p, text); });
}

}  // namespace

bool PlaybackFilter::passes(const std::string& var, const std::string& src) const {
  if (!vars.empty() && !anyMatch(vars, var)) return false;
  if (anyMatch(novars, var)) return false;
  if (!srcs.empty() && !anyMatch(srcs, src)) return false;
  return !anyMatch(nosrcs, src);
}

bool PlaybackReader::open(const std::string& path, PlaybackFilter filter) {
  path_ = path;
  filter_ = std::move(filter);
  return seek(-1e300);
}

bool PlaybackReader::seek(double log_time) {
  reader_ = std::make_unique<AlogReader>();
  if (!reader_->open(path_)) {
    error_ = reader_->error();
    return false;
  }
  window_ = {};
  seek_ = log_time;
  read_upto_ = -1e300;
  eof_ = false;
  return true;
}

bool PlaybackReader::readBinary(PlaybackEntry& e) {
  // <MOOS_BINARY>File=<root>.blog,Offset=<N>,Bytes=<M></MOOS_BINARY>
  std::string spec = e.value.substr(13);
  spec = spec.substr(0, spec.find("</MOOS_BINARY>"));
  std::string file = tokStringParse(spec, "File", ',', '=');
  double offset = 0, bytes = 0;
  if (file.empty() || !setDoubleOnString(offset, tokStringParse(spec, "Offset", ',', '=')) ||
      !setDoubleOnString(bytes, tokStringParse(spec, "Bytes", ',', '=')))
    return false;
  const std::string blog = (std::filesystem::path(path_).parent_path() / file).string();
  if (blog != blog_name_) {
    blog_.close();
    blog_.clear();
    blog_.open(blog, std::ios::binary);
    blog_name_ = blog;
  }
  if (!blog_) return false;
  e.value.assign(static_cast<size_t>(bytes), '\0');
  blog_.seekg(static_cast<std::streamoff>(offset));
  blog_.read(e.value.data(), static_cast<std::streamsize>(bytes));
  if (!blog_) {
    blog_.clear();
    return false;
  }
  e.binary = true;
  return true;
}

// Reads until the window holds everything up to kWindow log seconds past its earliest entry.
bool PlaybackReader::fill() {
  AlogEntry a;
  while (!eof_ && (window_.empty() ||
                   (read_upto_ < window_.top().time + kWindow && window_.size() < kMaxWindow))) {
    if (!reader_->nextEntry(a)) {
      eof_ = true;
      log_start_ = reader_->logStart();
      break;
    }
    if (!log_start_) log_start_ = reader_->logStart();
    read_upto_ = std::max(read_upto_, a.timestamp);
    if (a.timestamp < seek_) continue;
    PlaybackEntry e;
    e.time = a.timestamp;
    e.var.assign(a.var);
    std::string src(a.src);
    e.src = biteString(src, ':');  // "app:aux" when logged with LogAuxSrc
    e.aux = src;
    if (!filter_.passes(e.var, e.src)) continue;
    e.value.assign(trimmedValue(a));
    if (strBegins(e.value, "<MOOS_BINARY>")) {
      if (!readBinary(e)) continue;  // the .blog is missing or short: nothing to replay
    } else {
      e.numeric = numericValue(a, e.number);
    }
    e.seq = seq_++;
    window_.push(std::move(e));
  }
  return !window_.empty();
}

bool PlaybackReader::next(PlaybackEntry& out) {
  if (!fill()) return false;
  out = window_.top();
  window_.pop();
  last_time_ = std::max(last_time_, out.time);
  return true;
}

std::optional<double> PlaybackReader::peekTime() {
  if (!fill()) return std::nullopt;
  return window_.top().time;
}
