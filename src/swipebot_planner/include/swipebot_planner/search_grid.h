// ROS-free grid model of the planner: the costmap_2d cost scale, the grid geometry and the search grid
// (per-cell step factor plus movable-object zones) that AStarPlanner searches.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swipebot_planner
{
// Costs as costmap_2d: 0 free, 1..252 non-lethal, 253 inscribed, 254 lethal, 255 unknown.
constexpr uint8_t kCostFree = 0;
constexpr uint8_t kCostMaxNonLethal = 252;
constexpr uint8_t kCostInscribed = 253;
constexpr uint8_t kCostLethal = 254;
constexpr uint8_t kCostUnknown = 255;
constexpr float kBlocked = std::numeric_limits<float>::infinity();

/** Inverse of costmap_2d's Costmap2DPublisher scale: OccupancyGrid 0..100 / -1 -> 0..255. */
uint8_t costFromOccupancy(int8_t value);

struct Cell
{
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const
  {
    return x == o.x && y == o.y;
  }
};

/** Row-major grid geometry: cell (x, y) covers [origin + x*res, origin + (x+1)*res), metres in the map frame. */
struct GridGeometry
{
  int width = 0;
  int height = 0;
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m, map frame, corner of cell (0, 0)
  double origin_y = 0.0;

  bool contains(const Cell& c) const
  {
    return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height;
  }
  /** False when the point is off the grid. */
  bool worldToCell(const Eigen::Vector2d& p, Cell* cell) const;
  Eigen::Vector2d cellCenter(const Cell& c) const;
  /** Same size, resolution and origin (to a micrometre): a cell index means the same place in both. */
  bool sameGeometry(const GridGeometry& other) const;
};

/** A costmap in costmap_2d's cost scale, one byte per cell (row-major). */
struct CostGrid : GridGeometry
{
  std::vector<uint8_t> cost;
  uint8_t at(const Cell& c) const
  {
    return cost[static_cast<size_t>(c.y) * width + c.x];
  }
};

/** A movable object as the planner prices it: footprint polygon in the map frame, push cost in seconds. */
struct MovableObject
{
  uint32_t id = 0;
  std::vector<Eigen::Vector2d> footprint;  // convex hull, m, map frame
  double push_cost = 0.0;                  // s to push it clear
  double keep_out = 0.0;                   // m: a blocked object's lethal margin (a fragile class's keep_out_m)
};

struct SearchGridParams
{
  double cost_weight = 3.0;       // a step costs length * (1 + cost_weight * cost / 252)
  double nominal_speed = 0.3;     // m/s: a push cost of t seconds is charged as t * nominal_speed metres
  double robot_radius = 0.25;     // m: an object's zone is its footprint dilated by this
  double footprint_margin = 0.1;  // m: lethal cells farther than this from a footprint stay lethal in its zone
  bool allow_unknown = false;     // unknown cells traversable, at unknown_cost
  double unknown_cost = 252.0;    // the cost (0..252, costmap_2d scale) an unknown cell is priced at when allowed
  bool allow_push = true;         // false: the lethal baseline, every movable object is blocked (no zones)
  std::string validate() const;   // empty when valid, else the reason
};

/**
 * What the search sees: per cell a step factor (>= 1, kBlocked when not traversable) and an object zone
 * index (0 = none, k = zone k). Entering zone k from a cell not in zone k charges zone_charge[k] cells.
 * Arrays are padded by one blocked cell on each side so that the search needs no bounds checks:
 * index(x, y) = (y + 1) * stride + (x + 1).
 */
struct SearchGrid : GridGeometry
{
  int stride = 0;
  std::vector<float> factor;          // padded
  std::vector<uint16_t> zone;         // padded
  std::vector<float> zone_charge;     // [0] = 0; in cells (metres / resolution)
  std::vector<uint32_t> zone_object;  // [0] = 0; object id of each zone
  std::vector<uint8_t> raw_cost;      // unpadded costmap_2d cost (empty when built from factors)
  uint64_t version = 0;               // changes whenever the content changes (plan caching)

  /** An all-free grid of the given size (factor 1, no zones). */
  void reset(const GridGeometry& geometry);
  int index(const Cell& c) const
  {
    return (c.y + 1) * stride + (c.x + 1);
  }
  Cell cellOf(int idx) const
  {
    return Cell{ idx % stride - 1, idx / stride - 1 };
  }
  float factorAt(const Cell& c) const
  {
    return factor[index(c)];
  }
  uint16_t zoneAt(const Cell& c) const
  {
    return zone[index(c)];
  }
  /** Object id of the zone at p, 0 when none or off the grid. */
  uint32_t objectAt(const Eigen::Vector2d& p) const;
  /** A fresh version number (process-wide counter). */
  static uint64_t nextVersion();
};

/** Step factor of a costmap_2d cost (kBlocked for inscribed, lethal and -- unless allowed -- unknown). */
float stepFactor(uint8_t cost, const SearchGridParams& params);

/**
 * True when cell c (on the grid) holds an obstacle for what moves through it -- the robot's look-ahead, a pushed
 * object's sweep: a lethal cell, or an unknown one where the grid does not let the robot into unknown space.
 * Inflation is not an obstacle here. Needs raw_cost.
 */
inline bool obstacleAt(const SearchGrid& grid, const Cell& c)
{
  const uint8_t raw = grid.raw_cost[static_cast<size_t>(c.y) * grid.width + c.x];
  return raw == kCostLethal || (raw == kCostUnknown && !(grid.factorAt(c) < kBlocked));
}

/**
 * Build the search grid: costs -> factors; each movable object's footprint dilated by the robot radius
 * becomes its zone (step factor 1 inside: the push cost replaces the inflated cost there; lethal cells
 * farther than footprint_margin from the footprint -- walls, other obstacles -- stay blocked, and so does a
 * zone cell closer than robot_radius to one of them: the robot centre there would touch that obstacle, not
 * just the object); blocked_objects (e.g. those found too heavy, before the costmap has caught up; fragile ones) are
 * rasterised as blocked with the same dilation plus their keep_out, over any zone: a fragile object's keep-out is
 * never a pushed object's own lethal cells, however near the two stand. With allow_push false every movable object
 * is blocked too.
 * heavy_objects (too heavy to push, never fragile) are blocked the same way except in cells nearer to a
 * movable footprint than to theirs: perceived footprints of neighbouring boxes overlap, and the blocked
 * dilation of one must not close the push line through the other.
 */
SearchGrid buildSearchGrid(const CostGrid& costs, const std::vector<MovableObject>& movable,
                           const std::vector<MovableObject>& blocked_objects, const SearchGridParams& params,
                           const std::vector<MovableObject>& heavy_objects = {});

/** Distance (m) from p to the polygon (0 inside); a polygon of 1 or 2 points is a point or segment. */
double distanceToPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

/** Calls fn(cell, distance to footprint) for every cell whose centre lies within radius of the footprint. */
template <typename Fn>
void forEachCellNear(const GridGeometry& g, const std::vector<Eigen::Vector2d>& footprint, double radius, Fn fn)
{
  if (footprint.empty())
  {
    return;
  }
  Eigen::Vector2d lo = footprint[0], hi = footprint[0];
  for (const auto& v : footprint)
  {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor((lo.x() - radius - g.origin_x) / g.resolution)));
  const int y0 = std::max(0, static_cast<int>(std::floor((lo.y() - radius - g.origin_y) / g.resolution)));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor((hi.x() + radius - g.origin_x) / g.resolution)));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor((hi.y() + radius - g.origin_y) / g.resolution)));
  for (int y = y0; y <= y1; ++y)
  {
    for (int x = x0; x <= x1; ++x)
    {
      const Cell c{ x, y };
      const double d = distanceToPolygon(g.cellCenter(c), footprint);
      if (d <= radius)
      {
        fn(c, d);
      }
    }
  }
}

}  // namespace swipebot_planner
