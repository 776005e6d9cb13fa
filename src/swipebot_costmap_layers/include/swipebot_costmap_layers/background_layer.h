// BackgroundLayer: where the camera saw the environment itself. A cell whose obstacle height band the camera last
// saw as the background class -- a wall, or an unclassified obstacle such as an oil barrel (label 0) -- is 254 in the
// layer's own grid, published on /costmap/background; every other cell is 0. The master grid is left as it is: walls
// are obstacles through the LIDAR (StaticLayer), and this layer only says which of those obstacles are no object to
// push. The planner's look recovery reads it: what the camera has seen as background is not worth driving to for a
// look (session 35: 10 of 12 looks in failed corridors were at walls). The evidence (world.background) is written by
// the cloud pipeline: background points inside the height band mark their cell, object-class points there clear it.
// Parameters (~<name>/): enabled.
#ifndef SWIPEBOT_COSTMAP_LAYERS_BACKGROUND_LAYER_H
#define SWIPEBOT_COSTMAP_LAYERS_BACKGROUND_LAYER_H

#include <string>

#include "swipebot_costmap_layers/layer.h"

namespace swipebot_costmap_layers
{
class BackgroundLayer : public Layer
{
public:
  void updateBounds(double robot_x, double robot_y, Bounds& bounds) override;
  /// Renders world.background into the layer's grid; master is not written.
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  void reset() override;
  void matchSize() override;
  const CostmapGrid* grid() const override
  {
    return &grid_;
  }
  std::string gridTopic() const override
  {
    return "background";
  }

protected:
  void onInitialize(const ParamReader& params) override;

private:
  CostmapGrid grid_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_BACKGROUND_LAYER_H
