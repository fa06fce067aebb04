#pragma once
/// Turns a fuzzer's bytes into bounded values. Past the end every read is 0, so any input, even
/// an empty one, decodes to something valid: the fuzzer explores values, never framing.
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace uav::fuzz {

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t word() { return static_cast<uint16_t>(byte() << 8 | byte()); }
  /// In [0, 1], 65,536 levels (0 and 1 included, so edges and exact values come up).
  double unit() { return word() / 65535.0; }
  double in(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// In [0, n); 0 when n is 0.
  int below(int n) { return n > 0 ? byte() % n : 0; }
  bool flag() { return byte() & 1; }
  /// 10^in(lo, hi): scales over many orders of magnitude.
  double logIn(double lo, double hi) { return std::pow(10.0, in(lo, hi)); }
  bool exhausted() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace uav::fuzz
