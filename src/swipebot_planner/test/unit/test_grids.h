// Grids and objects shared by the planner's unit tests (ROS-free).
#pragma once

#include <algorithm>
#include <cstdint>

#include "swipebot_planner/search_grid.h"

namespace swipebot_planner::test
{
/** A 6 m x 2 m corridor at 5 cm, walls lethal with inscribed cells within the robot radius. */
inline CostGrid corridor(double length = 6.0)
{
  CostGrid g;
  g.width = static_cast<int>(length / 0.05);
  g.height = 50;  // 2.5 m: wall rows at the top and bottom
  g.resolution = 0.05;
  g.cost.assign(static_cast<size_t>(g.width) * g.height, kCostFree);
  for (int y = 0; y < g.height; ++y)
  {
    for (int x = 0; x < g.width; ++x)
    {
      const double wy = g.cellCenter(Cell{ x, y }).y();
      uint8_t c = kCostFree;
      if (wy < 0.25 || wy > 2.25)
      {
        c = kCostLethal;
      }
      else if (wy < 0.5 || wy > 2.0)
      {
        c = kCostInscribed;
      }
      g.cost[static_cast<size_t>(y) * g.width + x] = c;
    }
  }
  return g;
}

inline MovableObject box(uint32_t id, double x0, double y0, double x1, double y1, double push_cost)
{
  MovableObject o;
  o.id = id;
  o.footprint = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  o.push_cost = push_cost;
  return o;
}

inline void markLethal(CostGrid* g, const MovableObject& o, double inflate, double keep_out = 0.0)
{
  // As the costmap paints an object: lethal over its footprint grown by keep_out (a fragile class's margin), and
  // inscribed for inflate beyond.
  for (int y = 0; y < g->height; ++y)
  {
    for (int x = 0; x < g->width; ++x)
    {
      const double d = distanceToPolygon(g->cellCenter(Cell{ x, y }), o.footprint);
      uint8_t& c = g->cost[static_cast<size_t>(y) * g->width + x];
      if (d <= keep_out)
      {
        c = kCostLethal;
      }
      else if (d <= keep_out + inflate)
      {
        c = std::max<uint8_t>(c, kCostInscribed);
      }
    }
  }
}
}  // namespace swipebot_planner::test
