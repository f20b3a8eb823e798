#include "omnitopo/core/state_bytes.h"

#include <array>
#include <bit>
#include <cmath>

namespace omnitopo {

void StateWriter::u32(std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void StateWriter::u64(std::uint64_t v) {
  for (int k = 0; k < 8; ++k) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void StateWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }

void StateWriter::f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }

void StateWriter::vec3(const Vec3& v) {
  f64(v.x());
  f64(v.y());
  f64(v.z());
}

void StateWriter::text(const std::string& s) {
  u64(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

StateReader::StateReader(const std::uint8_t* data, std::size_t size, std::size_t base, std::size_t budget_bytes)
    : data_(data), size_(size), base_(base), budget_(budget_bytes) {}

void StateReader::failAt(const std::string& message, const char* what) {
  if (ok()) error_ = Error{message, "checkpoint byte " + std::to_string(offset()) + " (" + what + ")"};
}

void StateReader::truncated(std::uint64_t count, std::size_t item_bytes, const char* what) {
  if (ok())
    error_ = Error{"truncated at byte " + std::to_string(base_ + size_) + ": " + std::to_string(count) + " items of " +
                       std::to_string(item_bytes) + " or more bytes announced at byte " + std::to_string(offset()),
                   std::string("checkpoint ") + what};
}

bool StateReader::spend(std::uint64_t count, std::size_t item_bytes) {
  if (item_bytes > 0 && count > budget_ / item_bytes) return false;
  budget_ -= static_cast<std::size_t>(count) * item_bytes;
  return true;
}

bool StateReader::take(std::size_t n, const char* what) {
  if (!ok()) return false;
  if (remaining() < n) {
    error_ = Error{"truncated at byte " + std::to_string(base_ + size_) + ": " + std::to_string(n) +
                       " more bytes needed at byte " + std::to_string(offset()),
                   std::string("checkpoint ") + what};
    return false;
  }
  return true;
}

std::uint8_t StateReader::u8(const char* what) {
  if (!take(1, what)) return 0;
  return data_[pos_++];
}

std::uint32_t StateReader::u32(const char* what) {
  if (!take(4, what)) return 0;
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(data_[pos_++]) << (8 * k);
  return v;
}

std::uint64_t StateReader::u64(const char* what) {
  if (!take(8, what)) return 0;
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(data_[pos_++]) << (8 * k);
  return v;
}

double StateReader::f64(const char* what) { return std::bit_cast<double>(u64(what)); }

float StateReader::f32(const char* what) { return std::bit_cast<float>(u32(what)); }

bool StateReader::flag(const char* what) {
  const std::uint8_t v = u8(what);
  if (v > 1) failAt("a flag must be 0 or 1, not " + std::to_string(v), what);
  return v == 1;
}

Vec3 StateReader::vec3(const char* what) {
  const double x = f64(what), y = f64(what), z = f64(what);
  return {x, y, z};
}

std::string StateReader::text(const char* what, std::size_t max_length) {
  const std::uint64_t n = u64(what);
  if (!ok()) return {};
  if (n > remaining()) {
    truncated(n, 1, what);
    return {};
  }
  if (n > max_length) {
    failAt("a text of " + std::to_string(n) + " bytes is longer than " + std::to_string(max_length), what);
    return {};
  }
  std::string s(reinterpret_cast<const char*>(data_ + pos_), static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return s;
}

double StateReader::finite(const char* what) {
  const double v = f64(what);
  if (ok() && !std::isfinite(v)) failAt("not finite", what);
  return ok() ? v : 0.0;
}

Vec3 StateReader::finiteVec3(const char* what) {
  const Vec3 v = vec3(what);
  if (ok() && !v.allFinite()) failAt("not finite", what);
  return ok() ? v : Vec3::Zero();
}

std::uint8_t StateReader::choice(const char* what, std::uint8_t count) {
  const std::uint8_t v = u8(what);
  if (ok() && v >= count) failAt(std::to_string(v) + " is not one of the " + std::to_string(count) + " values", what);
  return ok() ? v : 0;
}

namespace {
constexpr std::array<std::uint32_t, 256> crcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = crcTable();
}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = kCrcTable[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : s) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace omnitopo
