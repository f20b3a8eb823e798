#pragma once
// Reads typed values from fuzzer bytes; past the end it yields zeros, so every input is a valid program.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace omnitopo::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T take() {
    T v{};
    const std::size_t n = sizeof(T) <= size_ - pos_ ? sizeof(T) : size_ - pos_;
    std::memcpy(&v, data_ + pos_, n);
    pos_ += n;
    return v;
  }
  /// A value in [0, bound), bound > 0.
  std::uint32_t below(std::uint32_t bound) { return take<std::uint32_t>() % bound; }
  bool empty() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace omnitopo::fuzz
