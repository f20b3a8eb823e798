#pragma once
// sensor_msgs/PointCloud2's byte layout decoded without ROS: named fields at byte offsets inside each point of
// point_step bytes, rows of row_step bytes, either byte order. The ROS adapter fills a CloudView from the message
// (no copy of the data); the fuzz target feeds it arbitrary bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::harness {

/// sensor_msgs/PointField datatype codes.
enum class FieldType : std::uint8_t {
  Int8 = 1,
  Uint8 = 2,
  Int16 = 3,
  Uint16 = 4,
  Int32 = 5,
  Uint32 = 6,
  Float32 = 7,
  Float64 = 8
};

/// One sensor_msgs/PointField.
struct CloudField {
  std::string name;
  std::uint32_t offset = 0;   ///< bytes from the start of a point
  std::uint8_t datatype = 0;  ///< a FieldType code
  std::uint32_t count = 1;    ///< elements in the field
};

/// The parts of a sensor_msgs/PointCloud2 that say where the points are; data is not owned.
struct CloudView {
  std::uint32_t height = 0, width = 0;
  std::uint32_t point_step = 0, row_step = 0;  ///< bytes
  bool is_bigendian = false;
  std::vector<CloudField> fields;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  ///< bytes at data
};

/// The points of a cloud, in the cloud's own frame.
struct DecodedCloud {
  std::vector<Point3f> points;
  std::size_t non_finite = 0;  ///< points with a NaN or infinite coordinate: not in points, counted here
};

/// Decodes x, y, z (each float32 or float64) of every point. Error, naming the field, when x, y or z is missing,
/// of another type, or does not fit inside point_step; when row_step < width x point_step; or when the data holds
/// fewer than height x row_step bytes. Points with a non-finite coordinate are left out and counted (HARN-2).
Result<DecodedCloud> decodeCloud(const CloudView& cloud);

}  // namespace omnitopo::harness
