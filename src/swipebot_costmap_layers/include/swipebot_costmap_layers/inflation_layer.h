// InflationLayer (costmap_2d's formula): lethal cells of the master grid (static, unknown,
// unmovable, too heavy, fragile) inflated to 253 within the robot radius and
// 252 * exp(-cost_scaling_factor * (d - robot_radius)) out to inflation_radius; movable object
// cells inflated by their own cost (the push cost), never to 253/254. An unknown cell takes only
// an inscribed cost unless inflate_unknown (costmap_2d's rule).
// Parameters (~<name>/): enabled, inflation_radius, cost_scaling_factor, inflate_movable,
// movable_inflation_radius, movable_cost_scaling_factor, inflate_unknown. The inscribed radius is
// robot_radius.
#ifndef SWIPEBOT_COSTMAP_LAYERS_INFLATION_LAYER_H
#define SWIPEBOT_COSTMAP_LAYERS_INFLATION_LAYER_H

#include <cstdint>
#include <vector>

#include "swipebot_costmap_layers/layer.h"

namespace swipebot_costmap_layers
{
class InflationLayer : public Layer
{
public:
  void updateBounds(double robot_x, double robot_y, Bounds& bounds) override;
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  void matchSize() override;

protected:
  void onInitialize(const ParamReader& params) override;

private:
  struct Offset
  {
    int di;
    int dj;
    std::uint8_t lethal_cost;  ///< inflationCost at this distance
    float movable_factor;      ///< movableInflationCost / object cost at this distance
  };
  void computeKernel();

  double inflation_radius_{ 0.6 };
  double cost_scaling_factor_{ 10.0 };
  bool inflate_movable_{ true };
  bool inflate_unknown_{ false };
  double movable_inflation_radius_{ 0.6 };
  double movable_cost_scaling_factor_{ 10.0 };
  std::vector<Offset> lethal_kernel_;
  std::vector<Offset> movable_kernel_;
  std::vector<std::uint8_t> inflated_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_INFLATION_LAYER_H
