// A connection's receive buffer: bytes arrive at the tail, complete units are consumed at
// the head. Storage is not zero-filled when it grows (a 64 MiB packet would otherwise cost
// a 64 MiB memset); shrinkIfIdle() hands big storage back once it is empty.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string_view>

namespace moos::db {

class InputBuffer {
 public:
  std::string_view pending() const { return {data_.get() + head_, tail_ - head_}; }
  void consume(size_t n) {
    head_ += n;
    if (head_ == tail_) head_ = tail_ = 0;
  }
  // Makes at least `min_free` bytes free at the tail, and room for a whole unit of
  // `unit_size` bytes (0 = unknown) counted from the head.
  void reserve(size_t min_free, size_t unit_size) {
    // A unit that fits from the head needs no move: reading stops at its end at the latest.
    if (unit_size > tail_ - head_ && capacity_ - head_ >= unit_size) return;
    if (unit_size == 0 && capacity_ - tail_ >= min_free) return;
    const size_t used = tail_ - head_;
    const size_t need = std::max(used + min_free, unit_size);
    if (need <= capacity_) {
      std::memmove(data_.get(), data_.get() + head_, used);
    } else {
      const size_t grown = std::max(need, capacity_ * 2);
      auto bigger = std::make_unique_for_overwrite<char[]>(grown);
      if (used) std::memcpy(bigger.get(), data_.get() + head_, used);
      data_ = std::move(bigger);
      capacity_ = grown;
    }
    head_ = 0;
    tail_ = used;
  }
  char* tail() { return data_.get() + tail_; }
  size_t freeSpace() const { return capacity_ - tail_; }
  void filled(size_t n) { tail_ += n; }
  void clear() { head_ = tail_ = 0; }
  size_t capacity() const { return capacity_; }
  // Releases storage above `keep` bytes when nothing is buffered (never while a read into
  // it is pending).
  void shrinkIfIdle(size_t keep) {
    if (tail_ != head_ || capacity_ <= keep) return;
    data_ = std::make_unique_for_overwrite<char[]>(keep);
    capacity_ = keep;
    head_ = tail_ = 0;
  }

 private:
  std::unique_ptr<char[]> data_;
  size_t capacity_ = 0;
  size_t head_ = 0, tail_ = 0;
};

}  // namespace moos::db
