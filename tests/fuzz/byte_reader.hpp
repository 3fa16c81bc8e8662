#pragma once
// Turns a fuzzer's bytes into values: a minimal FuzzedDataProvider that also builds with g++ (the replay
// drivers of the normal and sanitizer builds). Reads past the end give zeros, so every input is usable.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace stride::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  bool bit() { return (u8() & 1) != 0; }
  // A value in [lo, hi] in 65536 steps.
  double range(double lo, double hi) { return lo + (hi - lo) * (u16() / 65535.0); }
  // Any double at all (NaN, infinities, denormals, 1e308), from 8 bytes.
  double raw() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(u8()) << (8 * i);
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  // Mostly range(lo, hi); about one time in 16 a hostile value instead.
  double value(double lo, double hi) {
    const std::uint8_t pick = u8();
    if (pick < 240) return range(lo, hi);
    switch (pick % 8) {
      case 0:
        return std::nan("");
      case 1:
        return INFINITY;
      case 2:
        return -INFINITY;
      case 3:
        return 1e308;
      case 4:
        return -1e308;
      case 5:
        return 0.0;
      case 6:
        return 4.9e-324;
      default:
        return raw();
    }
  }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace stride::fuzz
