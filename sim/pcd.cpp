#include "omnitopo/sim/pcd.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>

#include "omnitopo/core/contract.h"

namespace omnitopo::sim {

namespace {

struct Field {
  std::string name;
  std::size_t size = 4;
  char type = 'F';
  std::size_t count = 1;
};

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<std::size_t> parseSize(std::string_view word) {
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || ptr != word.data() + word.size()) return std::nullopt;
  return value;
}

std::optional<double> parseDouble(std::string_view word) {
  double value = 0.0;
  // from_chars does not accept a leading '+'; PCD writers do not emit one, but be lenient.
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ptr != word.data() + word.size() || word.empty()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
  if (ec != std::errc()) return std::nullopt;
  return value;
}

/// Takes the next line (without "\n" or "\r\n") from `rest`; false at the end.
bool nextLine(std::string_view& rest, std::string_view& line) {
  if (rest.empty()) return false;
  const std::size_t nl = rest.find('\n');
  line = rest.substr(0, nl);
  rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

/// LZF decompression (liblzf's format, as PCL writes binary_compressed); false on any malformed input.
bool lzfDecompress(std::string_view in, std::vector<unsigned char>& out) {
  std::size_t ip = 0;
  std::size_t op = 0;
  const std::size_t out_len = out.size();
  while (ip < in.size()) {
    const unsigned ctrl = static_cast<unsigned char>(in[ip++]);
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (ip + len > in.size() || op + len > out_len) return false;
      std::memcpy(out.data() + op, in.data() + ip, len);
      ip += len;
      op += len;
    } else {
      std::size_t len = ctrl >> 5;
      std::size_t back = (ctrl & 0x1fu) << 8;
      if (len == 7) {
        if (ip >= in.size()) return false;
        len += static_cast<unsigned char>(in[ip++]);
      }
      if (ip >= in.size()) return false;
      back += static_cast<unsigned char>(in[ip++]);
      len += 2;
      if (back + 1 > op || op + len > out_len) return false;
      std::size_t ref = op - back - 1;
      for (std::size_t k = 0; k < len; ++k) out[op++] = out[ref++];
    }
  }
  return op == out_len;
}

double readScalar(const unsigned char* p, std::size_t size) {
  if (size == 8) {
    double d = 0.0;
    std::memcpy(&d, p, 8);
    return d;
  }
  float f = 0.0f;
  std::memcpy(&f, p, 4);
  return f;
}

void keep(PointCloud& cloud, double x, double y, double z) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::abs(x) < 3.0e38 && std::abs(y) < 3.0e38 &&
      std::abs(z) < 3.0e38)
    cloud.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  else
    ++cloud.non_finite_skipped;
}

}  // namespace

Result<PointCloud> parsePcd(std::string_view bytes, const std::string& source) {
  std::string_view rest = bytes;
  std::string_view line;
  std::size_t line_no = 0;
  auto err = [&](const std::string& message) { return Error{message, source + ":" + std::to_string(line_no)}; };

  std::vector<Field> fields;
  std::optional<std::size_t> width, height, points;
  std::string data;
  bool have_size = false, have_type = false, have_count = false;
  while (data.empty()) {
    if (!nextLine(rest, line)) return Error{"no DATA line: the header ends before the data", source};
    ++line_no;
    const std::vector<std::string_view> w = splitWords(line);
    if (w.empty() || w[0].front() == '#') continue;
    const std::string_view key = w[0];
    const std::size_t n = w.size() - 1;
    if (key == "VERSION" || key == "VIEWPOINT") {
      continue;
    } else if (key == "FIELDS") {
      if (!fields.empty()) return err("FIELDS given twice");
      if (n == 0 || n > 256) return err("FIELDS needs 1..256 names");
      for (std::size_t i = 1; i <= n; ++i) fields.push_back(Field{std::string(w[i])});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (fields.empty()) return err(std::string(key) + " before FIELDS");
      if (n != fields.size())
        return err(std::string(key) + " has " + std::to_string(n) + " entries for " + std::to_string(fields.size()) +
                   " fields");
      for (std::size_t i = 0; i < n; ++i) {
        if (key == "TYPE") {
          if (w[i + 1].size() != 1 || std::string_view("FIU").find(w[i + 1][0]) == std::string_view::npos)
            return err("TYPE must be F, I or U, not '" + std::string(w[i + 1]) + "'");
          fields[i].type = w[i + 1][0];
          have_type = true;
        } else {
          const std::optional<std::size_t> v = parseSize(w[i + 1]);
          if (key == "SIZE") {
            if (!v || (*v != 1 && *v != 2 && *v != 4 && *v != 8))
              return err("SIZE must be 1, 2, 4 or 8, not '" + std::string(w[i + 1]) + "'");
            fields[i].size = *v;
            have_size = true;
          } else {
            if (!v || *v == 0 || *v > 4096) return err("COUNT must be 1..4096, not '" + std::string(w[i + 1]) + "'");
            fields[i].count = *v;
            have_count = true;
          }
        }
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      const std::optional<std::size_t> v = n == 1 ? parseSize(w[1]) : std::nullopt;
      if (!v) return err(std::string(key) + " needs one non-negative integer");
      (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = *v;
    } else if (key == "DATA") {
      if (n != 1) return err("DATA needs one of ascii, binary, binary_compressed");
      data = std::string(w[1]);
      if (data != "ascii" && data != "binary" && data != "binary_compressed")
        return err("DATA must be ascii, binary or binary_compressed, not '" + data + "'");
    } else {
      return err("unknown header line '" + std::string(key) + "'");
    }
  }
  (void)have_count;
  if (fields.empty()) return err("no FIELDS before DATA");
  if (!have_size || !have_type) return err("SIZE and TYPE are required before DATA");
  if (!width) return err("WIDTH missing");
  const std::size_t h = height.value_or(1);
  if (h != 0 && *width > std::numeric_limits<std::size_t>::max() / h) return err("WIDTH x HEIGHT overflows");
  const std::size_t wh = *width * h;
  const std::size_t n_points = points.value_or(wh);
  if (n_points != wh)
    return err("POINTS " + std::to_string(n_points) + " differs from WIDTH x HEIGHT = " + std::to_string(wh));

  // Locate x, y, z: offset in bytes within a point, and token index within an ascii line.
  std::size_t point_size = 0, tokens_per_point = 0;
  std::size_t offset[3] = {0, 0, 0}, token[3] = {0, 0, 0}, size[3] = {0, 0, 0}, field_index[3] = {0, 0, 0};
  bool found[3] = {false, false, false};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    for (int a = 0; a < 3; ++a) {
      if (f.name == std::string(1, static_cast<char>('x' + a))) {
        if (found[a]) return err("field " + f.name + " given twice");
        if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1)
          return err("field " + f.name + " must be TYPE F, SIZE 4 or 8, COUNT 1");
        found[a] = true;
        offset[a] = point_size;
        token[a] = tokens_per_point;
        size[a] = f.size;
        field_index[a] = i;
      }
    }
    point_size += f.size * f.count;
    tokens_per_point += f.count;
  }
  if (!found[0] || !found[1] || !found[2]) return err("FIELDS must include x, y and z");

  PointCloud cloud;
  const std::string_view body = rest;
  if (data == "ascii") {
    // Every point takes at least 2 bytes per token, so a count above that is a lie: reserve only what fits.
    cloud.points.reserve(std::min(n_points, body.size() / (2 * tokens_per_point) + 1));
    std::size_t seen = 0;
    while (nextLine(rest, line)) {
      ++line_no;
      const std::vector<std::string_view> w = splitWords(line);
      if (w.empty() || w[0].front() == '#') continue;
      if (seen == n_points) return err("more data than the " + std::to_string(n_points) + " declared points");
      if (w.size() != tokens_per_point)
        return err("expected " + std::to_string(tokens_per_point) + " values, found " + std::to_string(w.size()));
      double xyz[3];
      for (int a = 0; a < 3; ++a) {
        const std::optional<double> v = parseDouble(w[token[a]]);
        if (!v && w[token[a]] != "nan" && w[token[a]] != "NaN")
          return err("not a number: '" + std::string(w[token[a]]) + "'");
        xyz[a] = v.value_or(std::numeric_limits<double>::quiet_NaN());
      }
      keep(cloud, xyz[0], xyz[1], xyz[2]);
      ++seen;
    }
    if (seen != n_points)
      return Error{"truncated: declares " + std::to_string(n_points) + " points, has " + std::to_string(seen), source};
  } else if (data == "binary") {
    if (point_size != 0 && n_points > body.size() / point_size)
      return Error{"truncated: declares " + std::to_string(n_points) + " points of " + std::to_string(point_size) +
                       " bytes, has " + std::to_string(body.size()) + " bytes of data",
                   source};
    cloud.points.reserve(n_points);
    const auto* base = reinterpret_cast<const unsigned char*>(body.data());
    for (std::size_t i = 0; i < n_points; ++i) {
      const unsigned char* p = base + i * point_size;
      keep(cloud, readScalar(p + offset[0], size[0]), readScalar(p + offset[1], size[1]),
           readScalar(p + offset[2], size[2]));
    }
  } else {  // binary_compressed: uint32 compressed size, uint32 uncompressed size, LZF data, fields SoA
    if (body.size() < 8) return Error{"truncated: binary_compressed data has no size words", source};
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, body.data(), 4);
    std::memcpy(&uncompressed, body.data() + 4, 4);
    if (compressed > body.size() - 8)
      return Error{"truncated: declares " + std::to_string(compressed) + " compressed bytes, has " +
                       std::to_string(body.size() - 8),
                   source};
    if (point_size != 0 && n_points > std::numeric_limits<std::uint32_t>::max() / point_size)
      return Error{"declared points do not fit a binary_compressed block", source};
    if (uncompressed != n_points * point_size)
      return Error{"binary_compressed: uncompressed size " + std::to_string(uncompressed) + " differs from " +
                       std::to_string(n_points) + " points x " + std::to_string(point_size) + " bytes",
                   source};
    // LZF expands at most about 1:88 (a 3-byte back reference copies up to 264 bytes).
    if (uncompressed > 100 * std::size_t{compressed} + 64)
      return Error{"binary_compressed: uncompressed size is impossible for the compressed size", source};
    std::vector<unsigned char> raw(uncompressed);
    if (!lzfDecompress(body.substr(8, compressed), raw)) return Error{"binary_compressed: corrupt LZF data", source};
    std::size_t field_start[3] = {0, 0, 0};
    std::size_t acc = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      for (int a = 0; a < 3; ++a)
        if (field_index[a] == i) field_start[a] = acc;
      acc += fields[i].size * fields[i].count * n_points;
    }
    cloud.points.reserve(n_points);
    for (std::size_t i = 0; i < n_points; ++i)
      keep(cloud, readScalar(raw.data() + field_start[0] + i * size[0], size[0]),
           readScalar(raw.data() + field_start[1] + i * size[1], size[1]),
           readScalar(raw.data() + field_start[2] + i * size[2], size[2]));
  }
  OMNITOPO_ENSURES("SIM-2", cloud.points.size() + cloud.non_finite_skipped == n_points &&
                                cloud.points.capacity() <= 100 * bytes.size() + 1);
  return cloud;
}

Result<std::string> readFileBytes(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open file", path};
  in.seekg(0, std::ios::end);
  const std::streamoff len = in.tellg();
  if (len < 0) return Error{"cannot read file", path};
  if (static_cast<std::size_t>(len) > max_bytes)
    return Error{"file too large (" + std::to_string(len) + " bytes, limit " + std::to_string(max_bytes) + ")", path};
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(len), '\0');
  in.read(bytes.data(), len);
  if (!in) return Error{"cannot read file", path};
  return bytes;
}

Result<PointCloud> readPcdFile(const std::string& path) {
  Result<std::string> bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  return parsePcd(bytes.value(), path);
}

}  // namespace omnitopo::sim
