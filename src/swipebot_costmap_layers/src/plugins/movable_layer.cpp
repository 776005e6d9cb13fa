#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <pluginlib/class_list_macros.hpp>

#include "swipebot_costmap_layers/layered_costmap.h"
#include "swipebot_costmap_layers/object_layers.h"

namespace swipebot_costmap_layers
{
void MovableLayer::onInitialize(const ParamReader& params)
{
  cost_base_ = params.param("cost_base", cost_base_);
  cost_per_second_ = params.param("cost_per_second", cost_per_second_);
  if (!(cost_base_ >= 1.0 && cost_base_ <= kMaxNonLethal) || !(cost_per_second_ >= 0.0))
  {
    throw std::invalid_argument(name_ + ": cost_base must be in [1, 252] and cost_per_second >= 0");
  }
  matchSize();
}

std::uint8_t MovableLayer::objectCost(double push_cost_s) const
{
  const double c = std::round(cost_base_ + cost_per_second_ * std::max(0.0, push_cost_s));
  return static_cast<std::uint8_t>(std::min<double>(kMaxNonLethal, std::max(1.0, c)));
}

void MovableLayer::updateCosts(CostmapGrid& master, const CellBounds& bounds)
{
  for (const TrackedObject& obj : layered_costmap_->world().objects)
  {
    if (obj.state == kStateMovable)
    {
      paint(obj, 0.0, objectCost(obj.push_cost_s), true);
    }
  }
  // The object id goes with the cost, except under lethal cells (they stay lethal, untagged).
  mergeTagged(master, bounds, false);
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::MovableLayer, swipebot_costmap_layers::Layer)
