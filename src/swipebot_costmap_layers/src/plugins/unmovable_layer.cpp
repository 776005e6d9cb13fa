#include <pluginlib/class_list_macros.hpp>

#include <swipebot_msgs/semantic_classes.h>

#include "swipebot_costmap_layers/layered_costmap.h"
#include "swipebot_costmap_layers/object_layers.h"

namespace swipebot_costmap_layers
{
void UnmovableLayer::onInitialize(const ParamReader& /*params*/)
{
  matchSize();
}

void UnmovableLayer::updateCosts(CostmapGrid& master, const CellBounds& bounds)
{
  const WorldModel& world = layered_costmap_->world();
  for (const TrackedObject& obj : world.objects)
  {
    if (obj.state == kStateUnmovable)
    {
      paint(obj, 0.0, kLethalObstacle, true);
    }
    else if (obj.state == kStateFragile)
    {
      const swipebot_msgs::SemanticClass* cls = world.classes ? world.classes->find(obj.class_id) : nullptr;
      paint(obj, cls ? cls->keep_out_m : 0.0, kLethalObstacle, true);
    }
  }
  // Only the painted cells: the layer knows nothing of the rest, which stays what the layers below made it
  // (updateWithMax would write this grid's free background over the static layer's unknown cells).
  mergeTagged(master, bounds, true);
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::UnmovableLayer, swipebot_costmap_layers::Layer)
