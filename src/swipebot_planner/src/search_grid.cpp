#include "swipebot_planner/search_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace swipebot_planner
{
uint8_t costFromOccupancy(int8_t value)
{
  if (value < 0)
  {
    return kCostUnknown;
  }
  if (value >= 100)
  {
    return kCostLethal;
  }
  if (value == 99)
  {
    return kCostInscribed;
  }
  if (value == 0)
  {
    return kCostFree;
  }
  // Costmap2DPublisher maps cost c in 1..252 to 1 + (97 * (c - 1)) / 251 (integer division); invert to the
  // middle of the costs that publish as this value.
  const int v = value;
  const int lo = 1 + (251 * (v - 1) + 96) / 97;  // smallest c with 97 (c - 1) >= 251 (v - 1)
  const int hi = (251 * v + 96) / 97;            // largest c with 97 (c - 1) < 251 v
  return static_cast<uint8_t>(std::clamp((lo + hi) / 2, 1, 252));
}

bool GridGeometry::worldToCell(const Eigen::Vector2d& p, Cell* cell) const
{
  const double fx = (p.x() - origin_x) / resolution;
  const double fy = (p.y() - origin_y) / resolution;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height))
  {
    return false;
  }
  cell->x = static_cast<int>(fx);
  cell->y = static_cast<int>(fy);
  return true;
}

Eigen::Vector2d GridGeometry::cellCenter(const Cell& c) const
{
  return { origin_x + (c.x + 0.5) * resolution, origin_y + (c.y + 0.5) * resolution };
}

bool GridGeometry::sameGeometry(const GridGeometry& other) const
{
  return width == other.width && height == other.height && std::abs(resolution - other.resolution) < 1e-9 &&
         std::abs(origin_x - other.origin_x) < 1e-6 && std::abs(origin_y - other.origin_y) < 1e-6;
}

std::string SearchGridParams::validate() const
{
  if (!(cost_weight >= 0.0))
  {
    return "cost_weight must be >= 0";
  }
  if (!(nominal_speed > 0.0))
  {
    return "nominal_speed must be > 0";
  }
  if (!(unknown_cost >= 0.0 && unknown_cost <= kCostMaxNonLethal))
  {
    return "unknown_cost must be in [0, 252]";
  }
  if (!(robot_radius >= 0.0))
  {
    return "robot_radius must be >= 0";
  }
  if (!(footprint_margin >= 0.0))
  {
    return "footprint_margin must be >= 0";
  }
  return "";
}

uint64_t SearchGrid::nextVersion()
{
  static std::atomic<uint64_t> counter{ 0 };
  return ++counter;
}

void SearchGrid::reset(const GridGeometry& geometry)
{
  static_cast<GridGeometry&>(*this) = geometry;
  stride = width + 2;
  const size_t n = static_cast<size_t>(stride) * (height + 2);
  factor.assign(n, kBlocked);
  zone.assign(n, 0);
  for (int y = 0; y < height; ++y)
  {
    std::fill_n(factor.begin() + index(Cell{ 0, y }), width, 1.0f);
  }
  zone_charge.assign(1, 0.0f);
  zone_object.assign(1, 0);
  raw_cost.clear();
  version = nextVersion();
}

uint32_t SearchGrid::objectAt(const Eigen::Vector2d& p) const
{
  Cell c;
  if (!worldToCell(p, &c))
  {
    return 0;
  }
  return zone_object[zoneAt(c)];
}

float stepFactor(uint8_t cost, const SearchGridParams& params)
{
  if (cost == kCostUnknown)
  {
    return params.allow_unknown ? static_cast<float>(1.0 + params.cost_weight * params.unknown_cost / kCostMaxNonLethal)
                                : kBlocked;
  }
  if (cost >= kCostInscribed)
  {
    return kBlocked;
  }
  return static_cast<float>(1.0 + params.cost_weight * cost / static_cast<double>(kCostMaxNonLethal));
}

double distanceToPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon)
{
  const size_t n = polygon.size();
  if (n == 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  if (n == 1)
  {
    return (p - polygon[0]).norm();
  }
  bool inside = false;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
    if (n >= 3 && ((a.y() > p.y()) != (b.y() > p.y())) &&
        (p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()))
    {
      inside = !inside;
    }
  }
  return inside ? 0.0 : best;
}

SearchGrid buildSearchGrid(const CostGrid& costs, const std::vector<MovableObject>& movable,
                           const std::vector<MovableObject>& blocked_objects, const SearchGridParams& params,
                           const std::vector<MovableObject>& heavy_objects)
{
  SearchGrid grid;
  grid.reset(costs);
  grid.raw_cost = costs.cost;
  for (int y = 0; y < costs.height; ++y)
  {
    const uint8_t* row = &costs.cost[static_cast<size_t>(y) * costs.width];
    float* out = &grid.factor[grid.index(Cell{ 0, y })];
    for (int x = 0; x < costs.width; ++x)
    {
      out[x] = stepFactor(row[x], params);
    }
  }
  // Zones: a cell near two footprints belongs to the nearer one.
  std::vector<float> zone_distance;
  const int reach = static_cast<int>(std::ceil(params.robot_radius / costs.resolution));
  const double reach2 = params.robot_radius * params.robot_radius;
  // True when a lethal cell that is not this object's own (farther than footprint_margin from its footprint)
  // lies closer than robot_radius to c: the robot centre at c would touch it.
  const auto touchesForeign = [&](const Cell& c, const MovableObject& object)
  {
    const Eigen::Vector2d p = costs.cellCenter(c);
    for (int dy = -reach; dy <= reach; ++dy)
    {
      for (int dx = -reach; dx <= reach; ++dx)
      {
        const Cell n{ c.x + dx, c.y + dy };
        if (!costs.contains(n) || costs.at(n) != kCostLethal)
        {
          continue;
        }
        const Eigen::Vector2d q = costs.cellCenter(n);
        if ((q - p).squaredNorm() < reach2 && distanceToPolygon(q, object.footprint) > params.footprint_margin)
        {
          return true;
        }
      }
    }
    return false;
  };
  for (const MovableObject& object : params.allow_push ? movable : std::vector<MovableObject>())
  {
    if (object.footprint.empty() || grid.zone_charge.size() > 65535)
    {
      continue;
    }
    if (zone_distance.empty())
    {
      zone_distance.assign(grid.factor.size(), std::numeric_limits<float>::infinity());
    }
    const auto k = static_cast<uint16_t>(grid.zone_charge.size());
    grid.zone_charge.push_back(
        static_cast<float>(std::max(0.0, object.push_cost) * params.nominal_speed / costs.resolution));
    grid.zone_object.push_back(object.id);
    forEachCellNear(costs, object.footprint, params.robot_radius,
                    [&](const Cell& c, double d)
                    {
                      const int idx = grid.index(c);
                      const uint8_t raw = costs.at(c);
                      const bool wall = raw == kCostLethal && d > params.footprint_margin;
                      if (wall || d >= zone_distance[idx])
                      {
                        return;
                      }
                      zone_distance[idx] = static_cast<float>(d);
                      grid.zone[idx] = k;
                      grid.factor[idx] =
                          raw >= kCostInscribed && raw != kCostUnknown && touchesForeign(c, object) ? kBlocked : 1.0f;
                    });
  }
  const auto block = [&](const MovableObject& object)
  {
    forEachCellNear(costs, object.footprint, params.robot_radius + std::max(0.0, object.keep_out),
                    [&](const Cell& c, double)
                    {
                      const int idx = grid.index(c);
                      grid.zone[idx] = 0;
                      grid.factor[idx] = kBlocked;
                    });
  };
  if (!params.allow_push)
  {
    std::for_each(movable.begin(), movable.end(), block);
  }
  std::for_each(blocked_objects.begin(), blocked_objects.end(), block);
  for (const MovableObject& object : heavy_objects)
  {
    forEachCellNear(costs, object.footprint, params.robot_radius,
                    [&](const Cell& c, double d)
                    {
                      const int idx = grid.index(c);
                      if (grid.zone[idx] != 0 && zone_distance[idx] < d)
                      {
                        return;  // nearer to a movable object: its zone
                      }
                      grid.zone[idx] = 0;
                      grid.factor[idx] = kBlocked;
                    });
  }
  return grid;
}

}  // namespace swipebot_planner
