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
  mergeTagged(master, bounds, true);
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::ActionCostLayer, swipebot_costmap_layers::Layer)
