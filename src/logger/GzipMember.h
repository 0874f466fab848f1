// gzip for CompressAlogs (essentials.md §4.2): the .alog.gz/.xlog.gz are written as a series
// of complete gzip members, one per chunk handed to the disk. A file made of whole members is
// a valid gzip file (RFC 1952 §2.2; gzip, zcat and Boost read it as one stream), so whatever
// pLogger has written so far can be read back even if it is killed, and a clean close needs
// no extra trailer. The only translation unit that includes Boost.Iostreams.
#pragma once

#include <optional>
#include <string>
#include <string_view>

// `plain` as one gzip member (header, deflate data, CRC-32 and length trailer). Throws
// std::runtime_error if zlib fails (only when out of memory).
std::string gzipMember(std::string_view plain);

// Everything a gzip file (one or more members) decompresses to, or nothing with `error` if
// it is not valid gzip or ends inside a member.
std::optional<std::string> gunzip(std::string_view compressed, std::string& error);
