#include <pluginlib/class_list_macros.hpp>

#include "swipebot_costmap_layers/layered_costmap.h"
#include "swipebot_costmap_layers/object_layers.h"

namespace swipebot_costmap_layers
{
void ActionCostLayer::onInitialize(const ParamReader& /*params*/)
{
  matchSize();
}

void ActionCostLayer::updateCosts(CostmapGrid& master, const CellBounds& bounds)
{
  for (const TrackedObject& obj : layered_costmap_->world().objects)
  {
    if (obj.state == kStateMovable || obj.state == kStateTooHeavy)
    {
      // A too-heavy object will not move: lethal while it is tracked.
      paint(obj, 0.0, obj.state == kStateTooHeavy ? kLethalObstacle : kFreeSpace, true);
    }
  }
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
      master.objectIds()[k] = grid_.objectIds()[k];
      master.pushCosts()[k] = grid_.pushCosts()[k];
    }
  }
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::ActionCostLayer, swipebot_costmap_layers::Layer)
