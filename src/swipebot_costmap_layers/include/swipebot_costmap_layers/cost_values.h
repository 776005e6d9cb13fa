// Cost values and the inflation formula, as in costmap_2d (ROS-free).
#ifndef SWIPEBOT_COSTMAP_LAYERS_COST_VALUES_H
#define SWIPEBOT_COSTMAP_LAYERS_COST_VALUES_H

#include <cmath>
#include <cstdint>

namespace swipebot_costmap_layers
{
/// costmap_2d cost scale: 0 free ... 252 non-lethal, 253 inscribed, 254 lethal, 255 unknown.
constexpr std::uint8_t kFreeSpace = 0;
constexpr std::uint8_t kMaxNonLethal = 252;
constexpr std::uint8_t kInscribedInflatedObstacle = 253;
constexpr std::uint8_t kLethalObstacle = 254;
constexpr std::uint8_t kNoInformation = 255;

/// costmap_2d's InflationLayer::computeCost: the cost of a cell `distance_m` from the nearest
/// lethal cell. 254 at the obstacle, 253 within the inscribed radius, then
/// 252 * exp(-cost_scaling_factor * (d - inscribed_radius)).
inline std::uint8_t inflationCost(double distance_m, double inscribed_radius_m, double cost_scaling_factor)
{
  if (distance_m <= 0.0)
  {
    return kLethalObstacle;
  }
  if (distance_m <= inscribed_radius_m)
  {
    return kInscribedInflatedObstacle;
  }
  const double factor = std::exp(-cost_scaling_factor * (distance_m - inscribed_radius_m));
  return static_cast<std::uint8_t>((kInscribedInflatedObstacle - 1) * factor);
}

/// The inflation of a movable object whose own cells cost `object_cost` (< 253): the object's cost
/// within the inscribed radius (the robot would touch it: a push), decaying like inflationCost
/// beyond. Never lethal or inscribed.
inline std::uint8_t movableInflationCost(double distance_m, double inscribed_radius_m, double cost_scaling_factor,
                                         std::uint8_t object_cost)
{
  if (object_cost > kMaxNonLethal)
  {
    object_cost = kMaxNonLethal;
  }
  if (distance_m <= inscribed_radius_m)
  {
    return object_cost;
  }
  const double factor = std::exp(-cost_scaling_factor * (distance_m - inscribed_radius_m));
  return static_cast<std::uint8_t>(object_cost * factor);
}

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_COST_VALUES_H
