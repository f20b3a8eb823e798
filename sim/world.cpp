#include "omnitopo/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace omnitopo::sim {

namespace {
std::string str(const Vec3& v) {
  std::ostringstream os;
  os << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return os.str();
}

template <class T>
std::size_t capacityBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

/// Distance from p to the rock of a solid world: how far p is inside the carved free space, 0 when in rock.
double distanceToRock(const World& world, const Vec3& p) {
  double inside = 0.0;
  for (const Passage& passage : world.passages) inside = std::max(inside, clearanceInPassage(p, passage));
  for (const Box& box : world.free_boxes) {
    const double c = std::min((p - box.min).minCoeff(), (box.max - p).minCoeff());
    inside = std::max(inside, c);
  }
  return inside;  // a lower bound where carved shapes overlap: conservative for the start check
}
}  // namespace

Status World::validate() const {
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(bounds.min[i]) || !std::isfinite(bounds.max[i])) return Error{"bounds are not finite", "bounds"};
    if (!(bounds.min[i] < bounds.max[i]))
      return Error{std::string("inverted bounds: min.") + axis[i] + " = " + std::to_string(bounds.min[i]) +
                       " is not less than max." + axis[i] + " = " + std::to_string(bounds.max[i]),
                   "bounds"};
  }
  if (!start.allFinite()) return Error{"start is not finite", "start"};
  if ((start.array() <= bounds.min.array()).any() || (start.array() >= bounds.max.array()).any())
    return Error{"start " + str(start) + " is outside the bounds " + str(bounds.min) + " .. " + str(bounds.max),
                 "start"};
  return Ok{};
}

std::size_t World::memoryBytes() const {
  return name.capacity() + capacityBytes(passages) + capacityBytes(free_boxes) + capacityBytes(boxes) +
         capacityBytes(cylinders) + capacityBytes(points_W) + capacityBytes(triangles_W);
}

double distanceToGeometry(const World& world, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  if (world.solid) d = std::min(d, distanceToRock(world, p));
  for (const Box& box : world.boxes) d = std::min(d, distanceToBox(p, box));
  for (const Cylinder& cyl : world.cylinders) d = std::min(d, distanceToCylinder(p, cyl));
  for (const Point3f& q : world.points_W) d = std::min(d, (q.cast<double>() - p).norm());
  for (const Triangle& tri : world.triangles_W) d = std::min(d, distanceToTriangle(p, tri));
  return d;
}

std::string StartConflict::describe() const {
  switch (kind) {
    case Kind::Rock: return "the rock (outside every carved passage)";
    case Kind::Box: return "box " + std::to_string(index);
    case Kind::Cylinder: return "cylinder " + std::to_string(index);
    case Kind::Point: return "map point " + std::to_string(index);
    case Kind::Triangle: return "map triangle " + std::to_string(index);
  }
  return "geometry";
}

std::optional<StartConflict> findStartConflict(const World& world, double radius) {
  using K = StartConflict::Kind;
  const Vec3& p = world.start;
  if (world.solid) {
    const double d = distanceToRock(world, p);
    if (d < radius) return StartConflict{K::Rock, 0, d};
  }
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    const double d = distanceToBox(p, world.boxes[i]);
    if (d < radius) return StartConflict{K::Box, i, d};
  }
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const double d = distanceToCylinder(p, world.cylinders[i]);
    if (d < radius) return StartConflict{K::Cylinder, i, d};
  }
  for (std::size_t i = 0; i < world.points_W.size(); ++i) {
    const double d = (world.points_W[i].cast<double>() - p).norm();
    if (d < radius) return StartConflict{K::Point, i, d};
  }
  for (std::size_t i = 0; i < world.triangles_W.size(); ++i) {
    const double d = distanceToTriangle(p, world.triangles_W[i]);
    if (d < radius) return StartConflict{K::Triangle, i, d};
  }
  return std::nullopt;
}

Status checkStartClear(const World& world, double radius) {
  const std::optional<StartConflict> conflict = findStartConflict(world, radius);
  if (!conflict) return Ok{};
  std::ostringstream os;
  os << "start " << str(world.start) << " is inside or within the vehicle radius " << radius << " m of "
     << conflict->describe() << " (distance " << conflict->distance << " m)";
  return Error{os.str(), "start"};
}

}  // namespace omnitopo::sim
