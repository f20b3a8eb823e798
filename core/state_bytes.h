#pragma once
// The exact bytes of a run's state, for checkpoints (spec/checkpoint.md CKPT-1, CKPT-3): little-endian integers,
// every double as its IEEE-754 bit pattern (a resumed run must compute what the uninterrupted one did, bit for
// bit), and vectors with their capacity as well as their elements (the memory figures a report prints are
// capacities). Pure: bytes in memory, no IO. A reader never reads past its end and never allocates more than its
// budget: the first fault is kept as an Error naming the byte offset and the field, and later reads yield zeros.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo {

/// Appends state to a byte buffer.
class StateWriter {
 public:
  /// One byte.
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  /// Four bytes, little-endian.
  void u32(std::uint32_t v);
  /// Eight bytes, little-endian.
  void u64(std::uint64_t v);
  /// The double's IEEE-754 bits as u64 (exact: NaN payloads and signed zeros included).
  void f64(double v);
  /// The float's IEEE-754 bits as u32.
  void f32(float v);
  /// 0 or 1.
  void flag(bool v) { u8(v ? 1 : 0); }
  /// x, y, z as f64.
  void vec3(const Vec3& v);
  /// Its length as u64, then its bytes.
  void text(const std::string& s);
  /// A vector's size and capacity (u64 each), then each element through put(writer, element).
  template <class T, class Put>
  void vector(const std::vector<T>& v, const Put& put) {
    u64(v.size());
    u64(v.capacity());
    for (const T& x : v) put(*this, x);
  }
  /// The bytes written so far.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads state written by StateWriter from [data, data + size).
class StateReader {
 public:
  /// Bytes a reader lets vectors reserve in all, by default (a corrupt capacity must not exhaust memory).
  static constexpr std::size_t kDefaultBudget = std::size_t{1} << 28;
  /// base: the offset of data[0] in the file, so that errors name the file's byte.
  StateReader(const std::uint8_t* data, std::size_t size, std::size_t base = 0,
              std::size_t budget_bytes = kDefaultBudget);

  /// One byte (what: the field, for the error).
  std::uint8_t u8(const char* what);
  /// Four bytes, little-endian.
  std::uint32_t u32(const char* what);
  /// Eight bytes, little-endian.
  std::uint64_t u64(const char* what);
  /// A double from its bits.
  double f64(const char* what);
  /// A float from its bits.
  float f32(const char* what);
  /// A byte that must be 0 or 1.
  bool flag(const char* what);
  /// Three doubles.
  Vec3 vec3(const char* what);
  /// A string of at most max_length bytes.
  std::string text(const char* what, std::size_t max_length = 1u << 20);
  /// A double that must be finite.
  double finite(const char* what);
  /// A Vec3 that must be finite.
  Vec3 finiteVec3(const char* what);
  /// An enum stored as u8 that must be below count.
  std::uint8_t choice(const char* what, std::uint8_t count);

  /// A vector written by StateWriter::vector: its elements through get(reader, element&), its capacity reserved.
  /// Fails (v left empty) when the size exceeds what the bytes left can hold at min_item_bytes per element, the
  /// capacity is below the size, or reserving it would exceed the budget.
  template <class T, class Get>
  void vector(std::vector<T>& v, const char* what, std::size_t min_item_bytes, const Get& get) {
    v.clear();
    const std::uint64_t n = u64(what), cap = u64(what);
    if (!ok()) return;
    if (min_item_bytes > 0 && n > remaining() / min_item_bytes) return truncated(n, min_item_bytes, what);
    if (cap < n) return failAt("capacity below its size", what);
    if (!spend(cap, sizeof(T))) return failAt("capacity " + std::to_string(cap) + " exceeds the reader's budget", what);
    v.reserve(static_cast<std::size_t>(cap));
    for (std::uint64_t k = 0; k < n && ok(); ++k) {
      T x{};
      get(*this, x);
      v.push_back(std::move(x));
    }
    if (!ok()) v.clear();
  }

  /// Records that count items of at least item_bytes each do not fit in the bytes left ("truncated at byte N").
  void truncated(std::uint64_t count, std::size_t item_bytes, const char* what);
  /// Records a fault at the current byte (only the first fault is kept); `what` names the field.
  void failAt(const std::string& message, const char* what);
  /// Takes `count` items of item_bytes each from the allocation budget; false when it would be exceeded.
  bool spend(std::uint64_t count, std::size_t item_bytes);
  /// No fault so far.
  bool ok() const { return error_.message.empty(); }
  /// The first fault; precondition: !ok().
  const Error& error() const { return error_; }
  /// Bytes not read yet.
  std::size_t remaining() const { return size_ - pos_; }
  /// The file offset of the next byte.
  std::size_t offset() const { return base_ + pos_; }

 private:
  bool take(std::size_t n, const char* what);
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0, base_, budget_;
  Error error_;
};

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) of [data, data + size), continuing from crc (0 to start).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

/// FNV-1a 64-bit of a string: a short fingerprint of a config or a world.
std::uint64_t fnv1a64(const std::string& s);

}  // namespace omnitopo
