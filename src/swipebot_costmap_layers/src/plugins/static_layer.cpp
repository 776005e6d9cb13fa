#include "swipebot_costmap_layers/static_layer.h"

#include <algorithm>
#include <cmath>

#include <pluginlib/class_list_macros.hpp>

#include "swipebot_costmap_layers/geometry.h"
#include "swipebot_costmap_layers/layered_costmap.h"

namespace swipebot_costmap_layers
{
void StaticLayer::onInitialize(const ParamReader& params)
{
  track_unknown_ = params.param("track_unknown", false);
  track_unknown_space_ = params.param("track_unknown_space", false);
  use_lidar_ = params.param("use_lidar", true);
  explain_margin_ = params.param("explain_margin", 0.1);
  if (!(explain_margin_ >= 0.0))
  {
    throw std::invalid_argument(name_ + "/explain_margin must be >= 0");
  }
  matchSize();
  const std::string map_yaml = params.param<std::string>("static_map", "");
  if (!map_yaml.empty())
  {
    setStaticMap(loadStaticMap(map_yaml));
  }
}

void StaticLayer::matchSize()
{
  const CostmapGrid& m = layered_costmap_->master();
  grid_.resize(m.sizeX(), m.sizeY(), m.resolution(), m.originX(), m.originY());
  hits_.assign(grid_.numCells(), 0);
  explained_.assign(grid_.numCells(), 0);
  seen_.assign(grid_.numCells(), 0);
  static_costs_.assign(grid_.numCells(), kFreeSpace);
  if (has_static_map_)
  {
    setStaticMap(static_map_);
  }
}

void StaticLayer::setStaticMap(const StaticMap& map)
{
  static_map_ = map;
  has_static_map_ = true;
  for (int j = 0; j < grid_.sizeY(); ++j)
  {
    for (int i = 0; i < grid_.sizeX(); ++i)
    {
      double x, y;
      grid_.mapToWorld(i, j, x, y);
      std::uint8_t c = map.costAt(x, y);
      if (c == kNoInformation && !track_unknown_)
      {
        c = kFreeSpace;
      }
      static_costs_[grid_.index(i, j)] = c;
    }
  }
}

void StaticLayer::reset()
{
  std::fill(hits_.begin(), hits_.end(), 0);
  std::fill(seen_.begin(), seen_.end(), 0);
  grid_.reset();
}

void StaticLayer::consumeScans()
{
  WorldModel& world = layered_costmap_->world();
  for (const ScanObservation& scan : world.pending_scans)
  {
    if (!use_lidar_)
    {
      break;
    }
    int oi, oj;
    if (!grid_.worldToMap(scan.origin.x, scan.origin.y, oi, oj))
    {
      continue;
    }
    // Clear along every ray first, then mark every return: a ray grazing a wall passes through
    // the wall's cells just before its own end point and would erase its neighbours' returns.
    for (std::size_t k = 0; k < scan.ends.size(); ++k)
    {
      int ei, ej;
      grid_.worldToMap(scan.ends[k].x, scan.ends[k].y, ei, ej);
      raytraceLine(grid_, oi, oj, ei, ej, std::abs(ei - oi) + std::abs(ej - oj) + 1,
                   [&](int i, int j)
                   {
                     const std::size_t c = grid_.index(i, j);
                     hits_[c] = 0;
                     seen_[c] = 1;
                   });
    }
    for (std::size_t k = 0; k < scan.ends.size(); ++k)
    {
      int ei, ej;
      if (scan.hit[k] && grid_.worldToMap(scan.ends[k].x, scan.ends[k].y, ei, ej))
      {
        seen_[grid_.index(ei, ej)] = 1;
        if (!world.inRobotFootprint(scan.ends[k].x, scan.ends[k].y))
        {
          hits_[grid_.index(ei, ej)] = 1;
        }
      }
    }
  }
  world.pending_scans.clear();
}

void StaticLayer::markUnseenUnknown(const WorldModel& world)
{
  // The camera's floor and the robot's disc are looked at too: free_epoch holds both (proven free at some update;
  // SemanticCostmap::setRobotPose marks the disc there).
  const bool evidence = world.free_epoch.size() == seen_.size();
  for (std::size_t k = 0; k < seen_.size(); ++k)
  {
    if (evidence && world.free_epoch[k] != 0)
    {
      seen_[k] = 1;
    }
    if (!seen_[k] && grid_.costs()[k] == kFreeSpace)
    {
      grid_.costs()[k] = kNoInformation;
    }
  }
}

void StaticLayer::updateBounds(double /*robot_x*/, double /*robot_y*/, Bounds& bounds)
{
  if (!grid_.sameGeometry(layered_costmap_->master()))
  {
    matchSize();
  }
  consumeScans();
  // Explanations change with every object update, so the whole grid is re-evaluated.
  bounds.expand(grid_.originX(), grid_.originY(), grid_.originX() + grid_.sizeX() * grid_.resolution(),
                grid_.originY() + grid_.sizeY() * grid_.resolution());
}

void StaticLayer::updateCosts(CostmapGrid& master, const CellBounds& bounds)
{
  const WorldModel& world = layered_costmap_->world();
  std::fill(explained_.begin(), explained_.end(), 0);
  for (const TrackedObject& obj : world.objects)
  {
    rasterizePolygon(grid_, obj.footprint, explain_margin_, [&](int i, int j) { explained_[grid_.index(i, j)] = 1; });
  }
  std::copy(static_costs_.begin(), static_costs_.end(), grid_.costs().begin());
  if (track_unknown_space_)
  {
    markUnseenUnknown(world);
  }
  const double r = world.robot_radius;
  for (int j = bounds.min_j; j < bounds.max_j; ++j)
  {
    for (int i = bounds.min_i; i < bounds.max_i; ++i)
    {
      const std::size_t k = grid_.index(i, j);
      if (!hits_[k] || explained_[k])
      {
        continue;
      }
      double x, y;
      grid_.mapToWorld(i, j, x, y);
      if (world.robot_valid && std::hypot(x - world.robot.x, y - world.robot.y) <= r)
      {
        continue;  // the robot's own footprint is never an obstacle
      }
      grid_.costs()[k] = kLethalObstacle;
    }
  }
  for (int j = bounds.min_j; j < bounds.max_j; ++j)
  {
    for (int i = bounds.min_i; i < bounds.max_i; ++i)
    {
      const std::size_t k = grid_.index(i, j);
      const std::uint8_t c = grid_.costs()[k];
      std::uint8_t& m = master.costs()[k];
      if (c == kNoInformation)
      {
        if (m == kFreeSpace)
        {
          m = kNoInformation;  // unknown in the static map, nothing else known here
        }
      }
      else if (m == kNoInformation || m < c)
      {
        m = c;
      }
    }
  }
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::StaticLayer, swipebot_costmap_layers::Layer)
