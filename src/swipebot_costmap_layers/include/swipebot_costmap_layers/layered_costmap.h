// The layered costmap (ROS-free), after costmap_2d::LayeredCostmap: a master grid, an ordered
// list of layers and the world model they read. updateMap() resets the master grid inside the
// bounds the layers report and lets each layer write its costs, in order.
#ifndef SWIPEBOT_COSTMAP_LAYERS_LAYERED_COSTMAP_H
#define SWIPEBOT_COSTMAP_LAYERS_LAYERED_COSTMAP_H

#include <memory>
#include <vector>

#include "swipebot_costmap_layers/costmap_grid.h"
#include "swipebot_costmap_layers/layer.h"
#include "swipebot_costmap_layers/world_model.h"

namespace swipebot_costmap_layers
{
class LayeredCostmap
{
public:
  LayeredCostmap() = default;
  void resizeMap(int size_x, int size_y, double resolution, double origin_x, double origin_y);
  void addLayer(std::shared_ptr<Layer> layer)
  {
    layers_.push_back(std::move(layer));
  }
  /// One update: bounds from every enabled layer, reset the master inside them, updateCosts.
  void updateMap(double robot_x, double robot_y);
  void reset();

  CostmapGrid& master()
  {
    return master_;
  }
  const CostmapGrid& master() const
  {
    return master_;
  }
  WorldModel& world()
  {
    return world_;
  }
  const WorldModel& world() const
  {
    return world_;
  }
  const std::vector<std::shared_ptr<Layer>>& layers() const
  {
    return layers_;
  }
  /// Cells changed by the last update.
  const CellBounds& lastBounds() const
  {
    return last_bounds_;
  }

private:
  CostmapGrid master_;
  WorldModel world_;
  std::vector<std::shared_ptr<Layer>> layers_;
  CellBounds last_bounds_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_LAYERED_COSTMAP_H
