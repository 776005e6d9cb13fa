#include "swipebot_planner/look_recovery.h"

#include <cmath>
#include <limits>
#include <optional>

namespace swipebot_planner
{
std::string LookRecoveryParams::validate() const
{
  if (!(crossing_factor >= 1.0) || !std::isfinite(crossing_factor))
  {
    return "look_recovery_crossing_factor must be >= 1";
  }
  if (!(view_distance >= 0.0) || !std::isfinite(view_distance) || !(looked_radius >= 0.0) ||
      !std::isfinite(looked_radius))
  {
    return "look_recovery_view_distance and look_recovery_looked_radius must be >= 0";
  }
  if (!std::isfinite(wall_radius))
  {
    return "look_recovery_wall_radius must be finite (< 0: the background grid is not used)";
  }
  if (max_looks < 0)
  {
    return "look_recovery_max_looks must be >= 0";
  }
  if (!(dwell >= 0.0) || !std::isfinite(dwell) || !(timeout > 0.0) || !std::isfinite(timeout))
  {
    return "look_recovery_dwell must be >= 0, look_recovery_timeout > 0";
  }
  return "";
}

namespace
{
bool closed(uint8_t cost)
{
  return cost == kCostInscribed || cost == kCostLethal;
}

/** Cells of costs within radius of a lethal cell of background (same geometry): the walls the camera has seen. */
std::vector<bool> nearWalls(const CostGrid& costs, const CostGrid& background, double radius)
{
  std::vector<bool> near(costs.cost.size(), false);
  for (int y = 0; y < background.height; ++y)
  {
    for (int x = 0; x < background.width; ++x)
    {
      if (background.cost[static_cast<size_t>(y) * background.width + x] == kCostLethal)
      {
        // + 1e-6: a radius of whole cells takes the cells at just that distance, whatever the rounding.
        forEachCellNear(costs, { background.cellCenter(Cell{ x, y }) }, radius + 1e-6,
                        [&](const Cell& c, double) { near[static_cast<size_t>(c.y) * costs.width + c.x] = true; });
      }
    }
  }
  return near;
}
}  // namespace

SearchGrid relaxedGrid(const PlanningWorld& world, const std::vector<Eigen::Vector2d>& looked,
                       const LookRecoveryParams& params, const CostGrid* background)
{
  CostGrid costs = world.costs;
  std::vector<bool> relaxed(costs.cost.size(), false);
  const std::vector<bool> wall = background && params.wall_radius >= 0.0 && background->sameGeometry(costs)
                                     ? nearWalls(costs, *background, params.wall_radius)
                                     : std::vector<bool>(costs.cost.size(), false);
  for (int y = 0; y < costs.height; ++y)
  {
    for (int x = 0; x < costs.width; ++x)
    {
      const Cell c{ x, y };
      const size_t i = static_cast<size_t>(y) * costs.width + x;
      if (!closed(costs.cost[i]) || (wall[i] && costs.cost[i] == kCostLethal))
      {
        continue;
      }
      const Eigen::Vector2d centre = costs.cellCenter(c);
      bool seen = false;
      for (const Eigen::Vector2d& p : looked)
      {
        seen = seen || (centre - p).norm() <= params.looked_radius;
      }
      if (!seen)
      {
        costs.cost[i] = kCostMaxNonLethal;
        relaxed[i] = true;
      }
    }
  }
  // Tracked objects that are blocked (fragile with their keep-out, too heavy, set aside) are rasterised over these
  // costs as blocked: they stay blocked. Unknown cells are priced as a crossing too: else the way crosses a wall into
  // the unseen space beyond it and round (random:167's second look was at a corridor wall).
  SearchGrid grid = buildSearchGrid(costs, world.movable, world.blocked, world.params, world.heavy);
  for (int y = 0; y < grid.height; ++y)
  {
    for (int x = 0; x < grid.width; ++x)
    {
      const Cell c{ x, y };
      float& factor = grid.factor[grid.index(c)];
      const size_t i = static_cast<size_t>(y) * grid.width + x;
      if ((relaxed[i] || world.costs.cost[i] == kCostUnknown) && factor < kBlocked)
      {
        factor *= static_cast<float>(params.crossing_factor);
      }
    }
  }
  grid.version = SearchGrid::nextVersion();
  return grid;
}

bool obstacleView(const PlanningWorld& world, const SearchGrid& relaxed, const Path& path,
                  const LookRecoveryParams& params, ObstacleView* view)
{
  if (path.empty())
  {
    return false;
  }
  // The path sampled every quarter cell, from the robot on.
  Path samples{ path.front() };
  const double step = 0.25 * world.costs.resolution;
  for (size_t k = 1; k < path.size(); ++k)
  {
    const Eigen::Vector2d d = path[k] - path[k - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int i = 1; i <= n; ++i)
    {
      samples.push_back(path[k - 1] + d * (static_cast<double>(i) / n));
    }
  }
  const size_t none = samples.size();
  size_t entry = none;   // the first sample in a lethal, inscribed or zone cell
  size_t closes = none;  // the first in a lethal or inscribed cell outside any zone
  std::optional<Cell> look;
  for (size_t k = 0; k < samples.size() && !look; ++k)
  {
    Cell c;
    if (!world.costs.worldToCell(samples[k], &c))
    {
      return false;
    }
    const bool in_zone = relaxed.zoneAt(c) != 0;
    if (entry == none && (closed(world.costs.at(c)) || in_zone))
    {
      entry = k;
    }
    if (closes == none && closed(world.costs.at(c)) && !in_zone)
    {
      closes = k;
    }
    if (entry != none && world.costs.at(c) == kCostLethal && !in_zone)
    {
      look = c;
    }
  }
  if (!look && closes != none)
  {
    // Through a gap narrower than the robot: inscribed cells close it, no lethal one lies on the way. What closes it
    // is the lethal cell nearest to where the way enters them that the relaxed search may cross (not one looked at
    // already, nor a blocked object's).
    double best = std::numeric_limits<double>::infinity();
    const std::vector<Eigen::Vector2d> entered{ samples[closes] };
    forEachCellNear(
        world.costs, entered, params.looked_radius,
        [&](const Cell& c, double d)
        {
          if (world.costs.at(c) == kCostLethal && relaxed.zoneAt(c) == 0 && relaxed.factorAt(c) < kBlocked && d < best)
          {
            best = d;
            look = c;
          }
        });
  }
  if (!look)
  {
    return false;
  }
  view->look = world.costs.cellCenter(*look);
  view->from = samples.front();
  for (size_t j = entry; j-- > 0;)
  {
    if ((samples[j] - view->look).norm() >= params.view_distance)
    {
      view->from = samples[j];
      break;
    }
  }
  return true;
}

}  // namespace swipebot_planner
