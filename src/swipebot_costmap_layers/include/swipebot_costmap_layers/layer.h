// The layer interface, shaped after costmap_2d::Layer (ROS-free). Lifecycle:
//   initialize(parent, name, params) -> onInitialize()   once, parameters read here
//   updateBounds(robot_x, robot_y, bounds)              every update: grow the map-frame
//                                                       rectangle the layer will change
//   updateCosts(master, cell_bounds)                    every update, in plugin order: write
//                                                       the layer's costs into the master grid
//   reset()                                             forget everything (/costmap/clear)
//   matchSize()                                         the master grid was resized
// Layers are pluginlib plugins of base class swipebot_costmap_layers::Layer.
#ifndef SWIPEBOT_COSTMAP_LAYERS_LAYER_H
#define SWIPEBOT_COSTMAP_LAYERS_LAYER_H

#include <string>

#include "swipebot_costmap_layers/costmap_grid.h"
#include "swipebot_costmap_layers/param_reader.h"

namespace swipebot_costmap_layers
{
class LayeredCostmap;

/// Map-frame rectangle in metres (costmap_2d's min_x/min_y/max_x/max_y).
struct Bounds
{
  double min_x{ 1e30 };
  double min_y{ 1e30 };
  double max_x{ -1e30 };
  double max_y{ -1e30 };
  void expand(double x0, double y0, double x1, double y1);
};

/// How a layer's own grid is published as an OccupancyGrid.
enum class GridScale
{
  kCost,        ///< costmap_2d scale: 0->0, 1..252->1..98, 253->99, 254->100, 255->-1
  kPushSeconds  ///< push-cost seconds: min(98, round(2 s)) on object cells, lethal 100
};

class Layer
{
public:
  virtual ~Layer() = default;

  /// Reads the parameters through `params` (keys relative to the layer's namespace) and calls
  /// onInitialize(); throws std::invalid_argument on a bad parameter.
  void initialize(LayeredCostmap* parent, const std::string& name, const ParamReader& params);
  virtual void updateBounds(double robot_x, double robot_y, Bounds& bounds) = 0;
  virtual void updateCosts(CostmapGrid& master, const CellBounds& bounds) = 0;
  virtual void reset()
  {
  }
  virtual void matchSize()
  {
  }

  /// The layer's own grid (published on /costmap/<gridTopic()>), or nullptr.
  virtual const CostmapGrid* grid() const
  {
    return nullptr;
  }
  /// Suffix of the /costmap/<topic> the layer's grid is published on; empty: not published.
  virtual std::string gridTopic() const
  {
    return "";
  }
  virtual GridScale gridScale() const
  {
    return GridScale::kCost;
  }

  const std::string& name() const
  {
    return name_;
  }
  bool enabled() const
  {
    return enabled_;
  }

protected:
  virtual void onInitialize(const ParamReader& params) = 0;

  LayeredCostmap* layered_costmap_{ nullptr };
  std::string name_;
  bool enabled_{ true };
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_LAYER_H
