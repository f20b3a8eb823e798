#pragma once
// Field readers shared by the calibration parsers: every error names the source, line and column (1-based)
// and the field; internal to perception/, except loadYaml, which every YAML reader of the project uses
// (calibrations, world files in sim/, run configs in app/explore/).

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "omnitopo/core/result.h"

namespace omnitopo::perception::detail {

/// Thrown inside a parser and turned into an Error at its top: keeps the field checks short.
struct ParseError {
  Error error;
};

/// Parses YAML text into a document: refuses more than max_bytes and brackets nested deeper than 64 (they
/// exhaust yaml-cpp's stack); a syntax error is an Error at "source:line:column".
Result<YAML::Node> loadYaml(std::string_view text, const std::string& source, std::size_t max_bytes);

/// True when v is a whole number in [lo, hi]; checked before v is cast to an integer type (a cast out of
/// range is undefined behaviour).
bool isWholeIn(double v, double lo, double hi);

class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}
  /// "source:line:column" of node.
  std::string at(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const;
  /// Every key of map is one of allowed (unknown keys are errors, never ignored).
  void checkKeys(const YAML::Node& map, const std::string& field, std::initializer_list<const char*> allowed) const;
  YAML::Node required(const YAML::Node& map, const char* key, const std::string& field) const;
  std::string scalar(const YAML::Node& n, const std::string& field) const;
  double number(const YAML::Node& n, const std::string& field) const;
  int integer(const YAML::Node& n, const std::string& field) const;
  /// A sequence of finite numbers; count 0 accepts any length from 1 to 64.
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t count) const;
  /// A 4 x 4 rigid transform as 4 rows of 4 numbers with last row 0 0 0 1 and an orthonormal rotation.
  Eigen::Matrix4d rigid4x4(const YAML::Node& n, const std::string& field) const;

 private:
  std::string source_;
};

}  // namespace omnitopo::perception::detail
