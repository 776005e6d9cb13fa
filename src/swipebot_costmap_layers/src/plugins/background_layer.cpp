#include "swipebot_costmap_layers/background_layer.h"

#include <pluginlib/class_list_macros.hpp>

#include "swipebot_costmap_layers/cost_values.h"
#include "swipebot_costmap_layers/layered_costmap.h"

namespace swipebot_costmap_layers
{
void BackgroundLayer::onInitialize(const ParamReader& /*params*/)
{
  matchSize();
}

void BackgroundLayer::matchSize()
{
  const CostmapGrid& m = layered_costmap_->master();
  grid_.resize(m.sizeX(), m.sizeY(), m.resolution(), m.originX(), m.originY());
}

void BackgroundLayer::reset()
{
  grid_.reset();
}

void BackgroundLayer::updateBounds(double /*robot_x*/, double /*robot_y*/, Bounds& bounds)
{
  if (!grid_.sameGeometry(layered_costmap_->master()))
  {
    matchSize();
  }
  // The evidence changes with every cloud, anywhere in view: the whole grid, as the static layer.
  bounds.expand(grid_.originX(), grid_.originY(), grid_.originX() + grid_.sizeX() * grid_.resolution(),
                grid_.originY() + grid_.sizeY() * grid_.resolution());
}

void BackgroundLayer::updateCosts(CostmapGrid& /*master*/, const CellBounds& bounds)
{
  const WorldModel& world = layered_costmap_->world();
  if (world.background.size() != grid_.numCells())
  {
    return;
  }
  for (int j = bounds.min_j; j < bounds.max_j; ++j)
  {
    for (int i = bounds.min_i; i < bounds.max_i; ++i)
    {
      const std::size_t k = grid_.index(i, j);
      grid_.costs()[k] = world.background[k] ? kLethalObstacle : kFreeSpace;
    }
  }
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::BackgroundLayer, swipebot_costmap_layers::Layer)
