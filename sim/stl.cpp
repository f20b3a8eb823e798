#include "omnitopo/sim/stl.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "omnitopo/core/contract.h"
#include "omnitopo/sim/pcd.h"

namespace omnitopo::sim {

namespace {

/// Whitespace-separated tokens with their line numbers.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  /// The next token, or empty at the end.
  std::string_view next() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  /// Skips the rest of the current line (the solid's name).
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return line_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

bool parseFloat(std::string_view word, float& out) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || ptr != word.data() + word.size()) return false;
  if (!std::isfinite(value) || std::abs(value) > 3.0e38) return false;
  out = static_cast<float>(value);
  return true;
}

Result<std::vector<Triangle>> parseAscii(std::string_view bytes, const std::string& source) {
  Tokens tok(bytes);
  auto err = [&](const std::string& message) { return Error{message, source + ":" + std::to_string(tok.line())}; };
  auto expect = [&](std::string_view word) -> bool { return tok.next() == word; };
  if (tok.next() != "solid") return err("an ASCII STL starts with 'solid'");
  tok.skipLine();
  std::vector<Triangle> triangles;
  for (;;) {
    const std::string_view word = tok.next();
    if (word == "endsolid") break;
    if (word.empty()) return err("truncated: no 'endsolid'");
    if (word != "facet") return err("expected 'facet' or 'endsolid', found '" + std::string(word.substr(0, 40)) + "'");
    if (!expect("normal")) return err("expected 'normal' after 'facet'");
    float ignored = 0.0f;
    for (int i = 0; i < 3; ++i)
      if (!parseFloat(tok.next(), ignored)) return err("facet normal needs three finite numbers");
    if (!expect("outer") || !expect("loop")) return err("expected 'outer loop'");
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      if (!expect("vertex")) return err("expected 'vertex' (a facet has exactly three)");
      for (int i = 0; i < 3; ++i)
        if (!parseFloat(tok.next(), tri.v[static_cast<std::size_t>(k)][i]))
          return err("vertex needs three finite numbers");
    }
    if (!expect("endloop")) return err("expected 'endloop' after three vertices");
    if (!expect("endfacet")) return err("expected 'endfacet'");
    triangles.push_back(tri);
  }
  return triangles;
}

}  // namespace

Result<std::vector<Triangle>> parseStl(std::string_view bytes, const std::string& source) {
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    const std::size_t needed = 84 + 50 * std::size_t{count};
    const bool looks_ascii = bytes.substr(0, 5) == "solid" && bytes.find("facet") != std::string_view::npos;
    if (bytes.size() == needed || !looks_ascii) {
      if (bytes.size() != needed)
        return Error{"binary STL declares " + std::to_string(count) + " triangles (" + std::to_string(needed) +
                         " bytes) but has " + std::to_string(bytes.size()) + " bytes",
                     source};
      std::vector<Triangle> triangles;
      triangles.reserve(count);
      for (std::size_t i = 0; i < count; ++i) {
        const char* rec = bytes.data() + 84 + 50 * i;
        Triangle tri;
        for (std::size_t k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, rec + 12 + 12 * k, 12);
          for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(xyz[a]))
              return Error{"triangle " + std::to_string(i) + " has a non-finite vertex", source};
            tri.v[k][a] = xyz[a];
          }
        }
        triangles.push_back(tri);
      }
      OMNITOPO_ENSURES("SIM-2", triangles.size() * 50 + 84 == bytes.size());
      return triangles;
    }
  }
  Result<std::vector<Triangle>> result = parseAscii(bytes, source);
  // A facet takes more than 50 bytes of text, so memory stays proportional to the input.
  OMNITOPO_ENSURES("SIM-2", !result.ok() || result.value().size() * 50 <= bytes.size());
  return result;
}

Result<std::vector<Triangle>> readStlFile(const std::string& path) {
  Result<std::string> bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  return parseStl(bytes.value(), path);
}

}  // namespace omnitopo::sim
