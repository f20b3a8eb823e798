#pragma once
// Top-down map of a run, as in the paper's figures: an occupancy slice (obstacles, optionally the observed area),
// the flown trajectory, the topological graph (edges, waypoint and frontier nodes), the start, removed nodes and
// collisions, on metric axes with square pixels and y up (world convention), drawn into a PNG with cairo.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"

namespace omnitopo::report {

/// A point in the world's horizontal plane, metres.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// A straight segment between two world points, metres (a graph edge).
struct Segment2 {
  Point2 a;
  Point2 b;
};

/// An axis-aligned world rectangle, metres; min.x < max.x and min.y < max.y.
struct Bounds2 {
  Point2 min;
  Point2 max;
};

/// Values of OccupancySlice::cells.
namespace cell {
inline constexpr std::uint8_t kFree = 0;      ///< free, not (or not known to be) observed
inline constexpr std::uint8_t kOccupied = 1;  ///< obstacle
inline constexpr std::uint8_t kUnknown = 2;   ///< unknown (for a map as the planner saw it)
inline constexpr std::uint8_t kObserved = 3;  ///< free and observed by the sensor (shades the covered area)
}  // namespace cell

/// A 2D occupancy raster in the world frame: cell (ix, iy) covers [origin.x + ix r, origin.x + (ix+1) r] x
/// [origin.y + iy r, origin.y + (iy+1) r] with r = resolution_m.
struct OccupancySlice {
  Point2 origin;                    ///< world corner of cell (0, 0), its smallest x and y, metres
  double resolution_m = 0.1;        ///< cell edge, metres, > 0
  int width = 0;                    ///< cells along x, 1..32767
  int height = 0;                   ///< cells along y, 1..32767
  std::vector<std::uint8_t> cells;  ///< width * height values of cell::, index iy * width + ix (row iy = 0 is lowest y)
};

/// Everything a top-down map shows; every coordinate in world metres and finite. Empty parts are not drawn.
struct TopDownMap {
  std::string title;                     ///< above the map; may be empty
  std::optional<Bounds2> bounds;         ///< world bounds (frame of the map); default: the extent of the content
  std::optional<OccupancySlice> raster;  ///< obstacles and observed area
  std::vector<Point2> trajectory;        ///< flown path, in time order
  std::vector<Segment2> edges;           ///< graph edges
  std::vector<Point2> waypoints;         ///< visited graph nodes (blue dots)
  std::vector<Point2> frontiers;         ///< frontier graph nodes (orange dots)
  std::optional<Point2> start;           ///< start position (black triangle)
  std::vector<Point2> removed;           ///< nodes removed by correction or as unreachable (red crosses)
  std::vector<Point2> collisions;        ///< where the vehicle collided (red rings)
  int max_long_side_px = 1400;           ///< the image's longer side is at most this, 300..10000
};

/// The world-to-pixel transform of a map image: the same pixels per metre in x and y, y up.
struct MapView {
  Bounds2 world;          ///< the world rectangle inside the map frame, metres
  double px_per_m = 1.0;  ///< scale, pixels per metre
  double left_px = 0.0;   ///< image x of world.min.x
  double top_px = 0.0;    ///< image y of world.max.y
  /// Image position (x right, y down, pixels; pixel (i, j) spans [i, i+1) x [j, j+1)) of world point p_W.
  Point2 toPixel(Point2 p_W) const;
};

/// Image size and transform of a map.
struct MapLayout {
  int width_px = 0;
  int height_px = 0;
  MapView view;
};

/// Checks a map's inputs: an Error names the field, for example "waypoints[3].y: is NaN" or "raster.cells".
Status validate(const TopDownMap& map);

/// The image size and world-to-pixel transform drawTopDownMap uses for map (validated first).
Result<MapLayout> layoutTopDownMap(const TopDownMap& map);

/// Draws map into a PNG at png_path; an Error for invalid input or an unwritable path.
Status drawTopDownMap(const TopDownMap& map, const std::string& png_path);

}  // namespace omnitopo::report
