#include "LogRecordFormatter.h"

#include <cstdio>

#include "AlogFormat.h"

const std::string& LogRecordFormatter::sourceColumn(const CMOOSMsg& msg) const {
  source_.assign(msg.GetSource());
  if (options_.log_aux_src && !msg.GetSourceAux().empty())
    source_.append(":").append(msg.GetSourceAux());
  if (options_.mark_externals && !options_.community.empty() && !msg.GetCommunity().empty() &&
      msg.GetCommunity() != options_.community)
    source_.append("@").append(msg.GetCommunity());
  return source_;
}

void LogRecordFormatter::appendEntry(std::string& out, const CMOOSMsg& msg) const {
  const double t = msg.GetTime() - options_.log_start;
  const std::string& src = sourceColumn(msg);
  if (!options_.mark_data_type) {
    if (msg.IsDouble())
      appendAlogEntry(out, t, msg.GetKey(), src, msg.GetDouble(), options_.double_precision);
    else
      appendAlogEntry(out, t, msg.GetKey(), src, msg.GetString());
    return;
  }
  appendAlogEntryPrefix(out, t, msg.GetKey(), src);
  if (msg.IsDouble()) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "D:%-12.*f", options_.double_precision, msg.GetDouble());
    out.append(buf);
  } else {
    out.append("S:").append(msg.GetString());
  }
  out.append(" \n");
}

void LogRecordFormatter::appendBinaryEntry(std::string& alog, std::string& blog,
                                           uint64_t& blog_size, const std::string& blog_name,
                                           const CMOOSMsg& msg) const {
  const double t = msg.GetTime() - options_.log_start;
  const std::string& src = sourceColumn(msg);
  const size_t line_start = blog.size();
  appendAlogEntryPrefix(blog, t, msg.GetKey(), src);
  const uint64_t offset = blog_size + (blog.size() - line_start);
  blog.append(msg.GetString());
  blog.push_back('\n');
  blog_size += blog.size() - line_start;

  appendAlogEntryPrefix(alog, t, msg.GetKey(), src);
  alog.append("<MOOS_BINARY>File=").append(blog_name);
  alog.append(",Offset=").append(std::to_string(offset));
  alog.append(",Bytes=").append(std::to_string(msg.GetBinaryDataSize()));
  alog.append("</MOOS_BINARY>\n");  // binary entries have no trailing blank
}
