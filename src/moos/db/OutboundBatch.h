// Bytes ready for one client's socket, as a gather list: encoded packets in `bytes`, with
// large values spliced in by reference, so a value fanned out to many subscribers is
// stored once and written by writev() straight from that one copy.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace moos::db {

struct SharedPiece {
  size_t at;  // offset in `bytes` where `data` goes on the wire
  std::shared_ptr<const std::string> data;
};

struct OutboundBatch {
  std::string bytes;
  std::vector<SharedPiece> pieces;  // ascending `at`

  size_t size() const {
    size_t n = bytes.size();
    for (const SharedPiece& p : pieces) n += p.data->size();
    return n;
  }
  bool empty() const { return bytes.empty() && pieces.empty(); }
  void clear() {
    bytes.clear();
    pieces.clear();
  }
  // The wire bytes in one string (tests, fuzzing).
  std::string flatten() const {
    std::string out;
    size_t from = 0;
    for (const SharedPiece& p : pieces) {
      out.append(bytes, from, p.at - from);
      out.append(*p.data);
      from = p.at;
    }
    out.append(bytes, from, std::string::npos);
    return out;
  }
};

}  // namespace moos::db
