#include "omnitopo/perception/yaml_fields.h"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace omnitopo::perception::detail {

namespace {
bool flowTooDeep(std::string_view text, std::size_t& offset) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '[' || text[i] == '{') {
      if (++depth > 64) {
        offset = i;
        return true;
      }
    } else if ((text[i] == ']' || text[i] == '}') && depth > 0) {
      --depth;
    }
  }
  return false;
}
}  // namespace

Result<YAML::Node> loadYaml(std::string_view text, const std::string& source, std::size_t max_bytes) {
  if (text.size() > max_bytes) return Error{"file too large (" + std::to_string(text.size()) + " bytes)", source};
  if (std::size_t offset = 0; flowTooDeep(text, offset))
    return Error{"malformed YAML: brackets nested more than 64 deep (byte " + std::to_string(offset) + ")", source};
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    return Error{"malformed YAML: " + e.msg,
                 source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1)};
  }
}

std::string FieldReader::at(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return source_;
  return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void FieldReader::fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
  throw ParseError{Error{"field '" + field + "': " + message, at(node)}};
}

void FieldReader::checkKeys(const YAML::Node& map, const std::string& field,
                            std::initializer_list<const char*> allowed) const {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(kv.first, field, "keys must be plain words");
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(kv.first, field, "unknown key '" + key.substr(0, 64) + "' (allowed: " + list + ")");
    }
  }
}

YAML::Node FieldReader::required(const YAML::Node& map, const char* key, const std::string& field) const {
  const YAML::Node n = map[key];
  if (!n) fail(map, field.empty() ? std::string(key) : field + "." + key, "missing");
  return n;
}

std::string FieldReader::scalar(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field, "expected a single value");
  return n.Scalar();
}

double FieldReader::number(const YAML::Node& n, const std::string& field) const {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, field, "expected a number");
  if (!std::isfinite(v)) fail(n, field, "expected a finite number");
  return v;
}

bool isWholeIn(double v, double lo, double hi) { return v == std::floor(v) && v >= lo && v <= hi; }

int FieldReader::integer(const YAML::Node& n, const std::string& field) const {
  const double v = number(n, field);
  if (!isWholeIn(v, -1e9, 1e9)) fail(n, field, "expected an integer");
  return static_cast<int>(v);
}

std::vector<double> FieldReader::numbers(const YAML::Node& n, const std::string& field, std::size_t count) const {
  if (!n.IsSequence()) fail(n, field, "expected a sequence of numbers");
  if (count != 0 && n.size() != count) fail(n, field, "expected " + std::to_string(count) + " numbers");
  if (count == 0 && (n.size() == 0 || n.size() > 64)) fail(n, field, "expected 1 to 64 numbers");
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Matrix4d FieldReader::rigid4x4(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence() || n.size() != 4) fail(n, field, "expected 4 rows of 4 numbers");
  Eigen::Matrix4d T;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::vector<double> row = numbers(n[r], field + "[" + std::to_string(r) + "]", 4);
    for (std::size_t c = 0; c < 4; ++c) T(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
  }
  if (T.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) fail(n, field, "the last row must be [0, 0, 0, 1]");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  // Calibration files print rotations to about 16 digits; 1e-6 accepts them and refuses anything else.
  if (!(R.transpose() * R).isIdentity(1e-6) || std::abs(R.determinant() - 1.0) > 1e-6)
    fail(n, field, "the rotation part is not a rotation (orthonormal, determinant 1)");
  // Exactly rigid from here on: the nearest rotation of the printed one.
  T.topLeftCorner<3, 3>() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  return T;
}

}  // namespace omnitopo::perception::detail
