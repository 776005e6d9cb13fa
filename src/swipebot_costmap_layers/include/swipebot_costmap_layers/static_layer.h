// StaticLayer: unknown obstacles. LIDAR hits are remembered per cell and cleared by ray tracing
// (a ray that passes a cell proves it free); at each update a remembered hit is lethal unless a
// tracked object's footprint (grown by explain_margin) explains it -- the explanation is redone
// every update from the current objects, so an object first seen by LIDAR only is lethal until
// the camera recognises it. Optionally a map_server static map (occupied: lethal). The robot's
// own footprint is never marked. With track_unknown_space (costmap_2d's obstacle-layer name) a
// cell no sensor has looked at -- no LIDAR ray crossed or ended in it, the camera never saw its
// floor, the robot never stood on it -- is unknown (255), not free: beyond walls, in shadows.
// Parameters (~<name>/): enabled, static_map, track_unknown, track_unknown_space, explain_margin,
// use_lidar.
#ifndef SWIPEBOT_COSTMAP_LAYERS_STATIC_LAYER_H
#define SWIPEBOT_COSTMAP_LAYERS_STATIC_LAYER_H

#include <string>
#include <vector>

#include "swipebot_costmap_layers/layer.h"
#include "swipebot_costmap_layers/static_map.h"
#include "swipebot_costmap_layers/world_model.h"

namespace swipebot_costmap_layers
{
class StaticLayer : public Layer
{
public:
  void updateBounds(double robot_x, double robot_y, Bounds& bounds) override;
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  void reset() override;
  void matchSize() override;
  const CostmapGrid* grid() const override
  {
    return &grid_;
  }
  std::string gridTopic() const override
  {
    return "static";
  }
  /// Loads a map_server map into the layer (replaces the one from the parameter).
  void setStaticMap(const StaticMap& map);

protected:
  void onInitialize(const ParamReader& params) override;

private:
  void consumeScans();
  /// track_unknown_space: free cells no sensor has looked at become unknown in grid_.
  void markUnseenUnknown(const WorldModel& world);

  CostmapGrid grid_;
  std::vector<std::uint8_t> hits_;       ///< 1: a LIDAR return was seen here and not cleared since
  std::vector<std::uint8_t> explained_;  ///< per update: cells covered by a tracked object
  std::vector<std::uint8_t> seen_;       ///< 1: some sensor has looked at this cell (track_unknown_space)
  std::vector<std::uint8_t> static_costs_;
  StaticMap static_map_;
  bool has_static_map_{ false };
  bool track_unknown_{ false };
  bool track_unknown_space_{ false };
  bool use_lidar_{ true };
  double explain_margin_{ 0.1 };
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_STATIC_LAYER_H
