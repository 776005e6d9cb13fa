#include "swipebot_costmap_layers/object_layers.h"

#include <algorithm>

#include "swipebot_costmap_layers/geometry.h"
#include "swipebot_costmap_layers/layered_costmap.h"

namespace swipebot_costmap_layers
{
void ObjectLayer::matchSize()
{
  const CostmapGrid& m = layered_costmap_->master();
  grid_.resize(m.sizeX(), m.sizeY(), m.resolution(), m.originX(), m.originY());
  painted_.clear();
}

void ObjectLayer::reset()
{
  grid_.reset();
  painted_.clear();
}

void ObjectLayer::updateBounds(double /*robot_x*/, double /*robot_y*/, Bounds& bounds)
{
  // Objects move and vanish between updates: the layer repaints its objects each time, after
  // resetting only the cells painted last time (cheaper than the whole grid).
  if (!grid_.sameGeometry(layered_costmap_->master()))
  {
    matchSize();
  }
  for (const std::size_t k : painted_)
  {
    grid_.costs()[k] = grid_.defaultCost();
    grid_.objectIds()[k] = 0;
    grid_.pushCosts()[k] = 0.0f;
  }
  painted_.clear();
  bounds.expand(grid_.originX(), grid_.originY(), grid_.originX() + grid_.sizeX() * grid_.resolution(),
                grid_.originY() + grid_.sizeY() * grid_.resolution());
}

void ObjectLayer::paint(const TrackedObject& obj, double margin_m, std::uint8_t cost, bool tag)
{
  rasterizePolygon(grid_, obj.footprint, margin_m,
                   [&](int i, int j)
                   {
                     const std::size_t k = grid_.index(i, j);
                     painted_.push_back(k);
                     grid_.costs()[k] = std::max(grid_.costs()[k], cost);
                     if (tag)
                     {
                       grid_.objectIds()[k] = obj.id;
                       grid_.pushCosts()[k] = static_cast<float>(obj.push_cost_s);
                     }
                   });
}

void ObjectLayer::mergeTagged(CostmapGrid& master, const CellBounds& bounds, bool tag_lethal) const
{
  for (int j = bounds.min_j; j < bounds.max_j; ++j)
  {
    for (int i = bounds.min_i; i < bounds.max_i; ++i)
    {
      const std::size_t k = grid_.index(i, j);
      if (grid_.objectIds()[k] == 0)
      {
        continue;
      }
      std::uint8_t& m = master.costs()[k];
      if (m == kNoInformation || m < grid_.costs()[k])
      {
        m = grid_.costs()[k];
      }
      if (tag_lethal || m < kInscribedInflatedObstacle)
      {
        master.objectIds()[k] = grid_.objectIds()[k];
        master.pushCosts()[k] = grid_.pushCosts()[k];
      }
    }
  }
}

}  // namespace swipebot_costmap_layers
